import { defineConfig } from 'vite';

/** Vite builds the browser app from index.html; the simulation core in src/sim is shared with node. */
export default defineConfig({
  base: './',
  build: {
    outDir: 'dist',
    target: 'es2022',
    sourcemap: true,
    chunkSizeWarningLimit: 2000,
  },
  worker: { format: 'es' },
  server: { port: 5173, strictPort: false },
});
