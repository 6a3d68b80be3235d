/**
 * The public face of the numeric core: everything the worker, the CLI and the UI may use.
 * Pure TypeScript, no DOM, no worker API, no Node: it runs anywhere.
 */
export * from './systems/pointMass/pointMass.ts';
export * from './systems/pointMass/presets.ts';
export * from './systems/bounce/bounce.ts';
export * from './systems/bounce/presets.ts';
export * from './systems/index.ts';
export * from './systems/rope/rope.ts';
export * from './params.ts';
export * from './scenario.ts';
export * from './controls.ts';
export * from './objective.ts';
export * from './problemShape.ts';
export { compileModel, compileSystem } from './systems/physics.ts';
export * from './systems/pointMass/model.ts';
export * from './systems/bounce/model.ts';
export * from './systems/rope/model.ts';
export * from './problem.ts';
export * from './simulate.ts';
export * from './sensitivity.ts';
export * from './adjoint.ts';
export * from './finiteDifference.ts';
export * from './leastSquares.ts';
export * from './optimizers/optimizer.ts';
export * from './optimizers/gradientDescent.ts';
export * from './optimizers/minimize.ts';
export * from './stability.ts';
export * from './table.ts';
export * from './optimizers/lineSearch.ts';
export * from './optimizers/momentum.ts';
export * from './optimizers/adam.ts';
export * from './optimizers/gaussNewton.ts';
export * from './optimizers/lbfgs.ts';
export * from './checks.ts';
export * from './landscape.ts';
export * from './contours.ts';
export * from './numberFormat.ts';
export * from './optimizerMethods.ts';
export * from './lesson.ts';
export * from './system.ts';
export * from './slice.ts';
export * from './checkVerdict.ts';
export * from './runNotes.ts';
export * from './optimizers/stallEvidence.ts';
