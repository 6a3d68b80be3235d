// Vitest setup: loads the kernels of systems that keep them in a chunk of their own (System.load,
// src/core/systems/index.ts), as the worker and the CLI do at start.
import { loadSystems } from '../../src/core/systems/index.ts';

await loadSystems();
