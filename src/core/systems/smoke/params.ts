/**
 * The smoke's parameter table and size limits (a leaf: the description in smoke.ts and the presets
 * both read it).
 */
import type { ParamSpec, ParamValues } from '../../system.ts';

/** Grid sizes: 8 resolves a puff; 128 keeps one value and gradient of N = 60 steps near a second. */
export const SMOKE_MIN_CELLS = 8;
export const SMOKE_MAX_CELLS = 128;
/**
 * Most memory a smoke run may take, in bytes: the trajectory (8 nx (N + 1)) plus the optimizer's
 * vectors of the controls (SMOKE_CONTROL_VECTORS of 8 nu bytes: L-BFGS keeps 2 × 8 pairs and a few
 * more). 512 MB stays inside a browser tab's worker on a laptop; n = 128 then allows N ≈ 1,000 steps
 * with initial-velocity controls and N ≈ 40 with per-face forces.
 */
export const SMOKE_MAX_BYTES = 512e6;
export const SMOKE_CONTROL_VECTORS = 24;

/** Bytes a smoke run of these sizes takes (the estimate SMOKE_MAX_BYTES bounds). */
export function smokeRunBytes(nx: number, steps: number, nu: number): number {
  return 8 * nx * (steps + 1) + 8 * SMOKE_CONTROL_VECTORS * nu;
}

export const SMOKE_PARAMS: readonly ParamSpec[] = [
  {
    kind: 'number',
    name: 'cells',
    label: 'Grid cells n',
    unit: '',
    describe: 'Cells per side of the square grid (n × n cells of size 1/n).',
    default: 64,
    min: SMOKE_MIN_CELLS,
    max: SMOKE_MAX_CELLS,
    integer: true,
  },
  {
    kind: 'choice',
    name: 'projection',
    label: 'Pressure projection',
    unit: '',
    describe: 'How the velocity is made divergence-free each step.',
    default: 'exact',
    choices: [
      {
        value: 'exact',
        label: 'Exact (fast Poisson solve)',
        describe: 'A direct solve by cosine transforms: the divergence after it is 0 to rounding.',
      },
      {
        value: 'jacobi',
        label: 'Jacobi sweeps',
        describe: 'A fixed number of Jacobi sweeps (DiffTaichi uses 6): cheaper, leaves some divergence.',
      },
    ],
  },
  {
    kind: 'choice',
    name: 'boundary',
    label: 'Boundary',
    unit: '',
    describe:
      'What the square’s edges are: solid walls, or periodic (what leaves one side enters the opposite one).',
    default: 'walls',
    choices: [
      {
        value: 'walls',
        label: 'Solid walls',
        describe: 'No flow through the edges: the normal velocity there is 0.',
      },
      {
        value: 'periodic',
        label: 'Periodic',
        describe: 'The square wraps around like a torus: smoke leaving on the right comes back on the left.',
      },
    ],
  },
  {
    kind: 'number',
    name: 'jacobiSweeps',
    label: 'Jacobi sweeps K',
    unit: '',
    describe: 'Sweeps of the Jacobi projection (read only when the projection is Jacobi).',
    default: 6,
    min: 1,
    max: 200,
    integer: true,
  },
  {
    kind: 'number',
    name: 'buoyancy',
    label: 'Buoyancy β',
    unit: 'm/s²',
    describe: 'Upward acceleration per unit density (0: none; positive: the smoke rises).',
    default: 0,
    min: -100,
    max: 100,
  },
  {
    kind: 'number',
    name: 'puffRadius',
    label: 'Puff radius R',
    unit: 'm',
    describe: 'Radius of the starting puff; the target shapes are sized from it (the square is 1 m).',
    default: 0.12,
    min: 0.03,
    max: 0.4,
  },
  {
    kind: 'number',
    name: 'blur',
    label: 'Target blur σ',
    unit: 'm',
    describe:
      'Width of the blur applied to both densities before they are compared (0: none); a wider blur lets a distant target pull.',
    default: 0,
    min: 0,
    max: 0.3,
  },
  {
    kind: 'number',
    name: 'smoothness',
    label: 'Smoothness in time μ',
    unit: '',
    describe:
      'Weight of μ Σ ‖f_{i+1} − f_i‖² in the objective: forces that change from one step to the next cost this much (0: none).',
    default: 0,
    min: 0,
    max: 1,
  },
  {
    kind: 'number',
    name: 'sourceRate',
    label: 'Source rate',
    unit: '1/s',
    describe: 'Density added per second inside the source disk (0: no source).',
    default: 0,
    min: 0,
    max: 100,
  },
  {
    kind: 'number',
    name: 'sourceX',
    label: 'Source x',
    unit: 'm',
    describe: 'Centre of the source disk, x (the square is 1 m).',
    default: 0.5,
    min: 0,
    max: 1,
  },
  {
    kind: 'number',
    name: 'sourceY',
    label: 'Source y',
    unit: 'm',
    describe: 'Centre of the source disk, y.',
    default: 0.2,
    min: 0,
    max: 1,
  },
  {
    kind: 'number',
    name: 'sourceRadius',
    label: 'Source radius',
    unit: 'm',
    describe: 'Radius of the source disk.',
    default: 0.08,
    min: 0.01,
    max: 0.5,
  },
  {
    kind: 'number',
    name: 'windLattice',
    label: 'Wind lattice k',
    unit: '',
    describe: 'Bumps per side of the coarse wind basis (the wind control mode: 2 k² controls per step).',
    default: 4,
    min: 2,
    max: 16,
    integer: true,
  },
];

/** The parameter values of a smoke scenario with the defaults filled in (presets). */
export function smokeParams(values: Partial<Record<string, number | string>> = {}): ParamValues {
  const out: Record<string, number | string> = {};
  for (const spec of SMOKE_PARAMS) out[spec.name] = (values[spec.name] ?? spec.default) as number | string;
  return out;
}
