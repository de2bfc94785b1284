import react from '@vitejs/plugin-react';
import { defineConfig } from 'vitest/config';
import { chapterPreload } from './build/chapterPreload.ts';
import { contentSecurityPolicy, serviceWorker } from './build/offline.ts';
import { singleFileCopy } from './build/singleFile.ts';

// `base: './'` makes every asset URL relative, so `dist/` works from any sub-path.
export default defineConfig({
  base: './',
  plugins: [react(), contentSecurityPolicy(), chapterPreload(), serviceWorker(), singleFileCopy()],
  build: {
    target: 'es2022',
    sourcemap: false,
    chunkSizeWarningLimit: 1200,
    rolldownOptions: {
      output: {
        // A chapter's chunks are named for the chapter (rotation-….js, rotation-texts.ru-….js),
        // not for the file that starts them (parts.ts, texts.ru.ts), which every chapter shares.
        chunkFileNames: (chunk) => {
          const inChapter = chunk.facadeModuleId?.match(
            /\/src\/chapters\/(\w+)\/(\w+(?:\.\w+)?)\.tsx?$/,
          );
          if (!inChapter) return 'assets/[name]-[hash].js';
          const [, id, file] = inChapter;
          return file === 'parts' ? `assets/${id}-[hash].js` : `assets/${id}-${file}-[hash].js`;
        },
      },
    },
  },
  test: {
    include: ['tests/**/*.test.ts', 'tests/**/*.test.tsx'],
    setupFiles: ['tests/setup.ts'],
    environment: 'node',
  },
});
