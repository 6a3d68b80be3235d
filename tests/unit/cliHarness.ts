/**
 * The unit tests' one way to run the CLI in-process: run() (src/cli/run.ts) with an in-memory file
 * system, its stdout and stderr collected, and the files it writes kept by path.
 */
import { run } from '../../src/cli/run.ts';

/** What one in-process run gave: the exit code, the two streams and the files written. */
export interface CliResult {
  code: number;
  stdout: string;
  stderr: string;
  written: Map<string, Uint8Array>;
}

/**
 * Runs the CLI on `args` (a string is split at white space) with `files` as the only readable files;
 * any other path fails as Node's readFileSync does (code ENOENT).
 */
export function runCli(args: string | readonly string[], files: Record<string, string> = {}): CliResult {
  let stdout = '';
  let stderr = '';
  const written = new Map<string, Uint8Array>();
  const argv = typeof args === 'string' ? args.split(/\s+/).filter((a) => a !== '') : args;
  const code = run(argv, {
    stdout: (t) => void (stdout += t),
    stderr: (t) => void (stderr += t),
    readFile: (path) => {
      const text = files[path];
      if (text === undefined)
        throw Object.assign(new Error(`ENOENT: no such file or directory, open '${path}'`), {
          code: 'ENOENT',
        });
      return text;
    },
    writeFile: (path, bytes) => void written.set(path, bytes),
  });
  return { code, stdout, stderr, written };
}
