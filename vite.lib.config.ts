import { defineConfig } from 'vite';

/**
 * The library build (`npm run build:lib`): the core API (src/lib/index.ts, no DOM, no three) and
 * the three.js adapter (src/lib/three/index.ts) as ES modules in dist-lib/, three left to the
 * host's own copy; `tsc -p tsconfig.lib.json` writes their type declarations beside them.
 */
export default defineConfig({
  build: {
    outDir: 'dist-lib',
    emptyOutDir: true,
    copyPublicDir: false,
    target: 'es2022',
    sourcemap: true,
    minify: false,
    lib: {
      entry: { 'idle-gaze': 'src/lib/index.ts', 'idle-gaze-three': 'src/lib/three/index.ts' },
      formats: ['es'],
    },
    rollupOptions: { external: [/^three($|\/)/] },
  },
});
