// Vitest configuration: unit and property tests in Node. Browser tests live in tests/e2e (Playwright).
import { defineConfig } from 'vitest/config';

export default defineConfig({
  test: {
    include: ['tests/unit/**/*.test.ts'],
    environment: 'node',
    testTimeout: 30000,
    // Every system's kernels loaded before a test runs (System.load).
    setupFiles: ['tests/unit/setup.ts'],
  },
});
