/**
 * What a run must tell its user beside its numbers, in words shared by the app's readout and the
 * CLI: where a model's approximation gave way (the contacts-per-step cap), so that a trajectory that
 * looks odd says why.
 */
import type { Contact } from './system.ts';

/**
 * The sentence for the contacts that hit the model's cap of contacts per step (Contact.capped), or
 * null when none did: how many steps, the first few, and what the ball did there.
 */
export function contactCapNote(contacts: readonly Contact[], listed = 3): string | null {
  const capped = contacts.filter((c) => c.capped === true);
  if (capped.length === 0) return null;
  const first = capped[0]!;
  const steps = capped
    .slice(0, listed)
    .map((c) => c.step)
    .join(', ');
  const more = capped.length > listed ? `, … ${capped.length - listed} more` : '';
  const where = capped.length === 1 ? `step ${steps}` : `${capped.length} steps (${steps}${more})`;
  return `the cap of contacts per step was reached in ${where}: the ball was stopped at its last contact (${first.surface} at step ${first.step}) for the rest of the step instead of passing through a surface`;
}
