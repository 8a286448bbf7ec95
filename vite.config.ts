import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vite';

const here = (p: string): string => fileURLToPath(new URL(p, import.meta.url));

/**
 * Vite builds the browser app from index.html and the library's example pages under examples/
 * (they import the library by its package name, resolved here to its source, as the dev server
 * serves them); the simulation core in src/sim is shared with node.
 */
export default defineConfig({
  base: './',
  resolve: {
    alias: [
      { find: /^idle-gaze-sandbox\/three$/, replacement: here('./src/lib/three/index.ts') },
      { find: /^idle-gaze-sandbox$/, replacement: here('./src/lib/index.ts') },
    ],
  },
  build: {
    outDir: 'dist',
    target: 'es2022',
    sourcemap: true,
    chunkSizeWarningLimit: 2000,
    rollupOptions: { input: { main: here('./index.html'), walkers: here('./examples/walkers/index.html') } },
  },
  worker: { format: 'es' },
  server: { port: 5173, strictPort: false },
});
