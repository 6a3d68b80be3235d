/**
 * What can change in the store, by topic, and a version per topic. A store setter bumps the topics
 * of what it changed (`touch`); each view's row in the view table (viewTable.ts) names the topics
 * it reads, and the render scheduler (renderScheduler.ts) draws a view when one of them is newer than
 * what the view last drew. No one tells a view that it must redraw: the data says what changed.
 * This is an observable value in its cheapest form: one counter per topic, no listeners per view.
 */

/** The topics, each with what bumps it. */
export const TOPICS = [
  /** The whole scenario was replaced (setScenario), or everything must be drawn afresh (touchAll). */
  'scenario',
  /** A worker frame was taken in: the arc, the numbers, the history, the lesson's numbers. */
  'frame',
  /** The history scrubber moved, was answered, or left (the shown frame changed). */
  'recall',
  /** An edit of the scenario the views follow (keyframes, targets, a field's good value, a pin). */
  'edit',
  /** The fields' texts, messages or the step-size note (not the scenario they make). */
  'fieldTexts',
  /** The keyframe panel's texts and messages. */
  'objectiveTexts',
  /** The keyframe the target fields edit. */
  'selection',
  /** Play, pause, step and the speed. */
  'transport',
  /** The run's status line: paused, awaiting a step, a drag began, the worker's problems. */
  'status',
  /** A drag ended (the numbers and the chart show its last iterate; the chart syncs). */
  'drag',
  /** The timestep highlighted from the table. */
  'highlight',
  /** The table's page, its width, or whether it is on screen. */
  'tableWindow',
  /** The lesson: its step, the predicted arc and Trajectories switches. */
  'lesson',
  /** A loss landscape arrived, or whether it is on screen. */
  'landscape',
  /** The discontinuity lab's request or slice. */
  'slice',
  /** The rope's shown timestep (the time slider). */
  'timeStep',
  /** The main chart's view: true proportions. */
  'chartView',
  /** The convergence chart's scope (this run or all runs). */
  'convergenceScope',
  /** The pointer came over a chart, or it was resized, with Plotly behind its SVG (plotlySync.ts). */
  'plotlySync',
  /** The chart library arrived. */
  'charts',
] as const;

export type Topic = (typeof TOPICS)[number];

/** One version per topic; a bump is a new number larger than every earlier one. */
export class TopicVersions {
  private counter = 1;
  /** Starts with every topic at version 1, newer than any view has drawn (0): everything draws first. */
  private readonly versions = new Map<Topic, number>(TOPICS.map((t) => [t, 1]));
  /** Called after every bump (the app asks for an animation frame there). */
  changed: () => void = () => {};

  /** The newest version handed out (a view that draws now has seen everything up to it). */
  get now(): number {
    return this.counter;
  }

  /** Marks the topics changed. */
  touch(...topics: Topic[]): void {
    const v = ++this.counter;
    for (const t of topics) this.versions.set(t, v);
    this.changed();
  }

  /** Marks every topic changed (a new scenario, a new layout). */
  touchAll(): void {
    this.touch(...TOPICS);
  }

  /** The newest version among the topics. */
  latest(topics: readonly Topic[]): number {
    let v = 0;
    for (const t of topics) v = Math.max(v, this.versions.get(t) ?? 0);
    return v;
  }
}
