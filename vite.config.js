import { defineConfig } from 'vite';

export default defineConfig({
  server: { host: '127.0.0.1', port: 5173 },
  // Two pages: the lab (index.html) and Practice (practice.html), one build.
  build: { target: 'es2022', rollupOptions: { input: { main: 'index.html', practice: 'practice.html' } } },
  // Pre-bundle every dependency the app imports, the lazily loaded models too: otherwise the
  // dev server discovers them on first use and reloads the page.
  optimizeDeps: { include: ['gl-matrix', 'lil-gui', 'teapot', 'bunny', 'glsl-tokenizer/string.js'] },
  test: {
    include: ['tests/**/*.test.js'],
    // headless-gl is a native addon: one process per test file, not worker threads.
    pool: 'forks',
    testTimeout: 60_000,
    hookTimeout: 120_000,
  },
});
