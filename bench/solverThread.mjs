// Registers tsx in a Node worker thread, then runs the solver thread (solverThread.ts).
import { register } from 'tsx/esm/api';

register();
await import('./solverThread.ts');
