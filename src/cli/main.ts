/**
 * Entry point of the CLI (`npm run -s cli -- <command> [flags]`): wires run() (run.ts) to the
 * process's streams and file system and sets the exit code. All logic lives in run.ts.
 */
import { mkdirSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import { dirname } from 'node:path';
import { loadSystems } from '../core/systems/index.ts';
import { run } from './run.ts';

// A reader that closes the pipe early (`| head`) is not an error of ours: stop quietly.
process.stdout.on('error', (err: NodeJS.ErrnoException) => {
  if (err.code === 'EPIPE') process.exit(0);
  throw err;
});

// Systems whose kernels are a chunk of their own (the smoke's) load before the first problem.
await loadSystems();

process.exitCode = run(process.argv.slice(2), {
  stdout: (text) => void process.stdout.write(text),
  stderr: (text) => void process.stderr.write(text),
  readFile: (path) => readFileSync(path, 'utf8'),
  fileSize: (path) => statSync(path).size,
  writeFile: (path, bytes) => {
    mkdirSync(dirname(path), { recursive: true });
    writeFileSync(path, bytes);
  },
});
