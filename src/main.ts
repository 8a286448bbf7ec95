import './app/app.css';
import { bootApp } from './app/boot';
import { mountPanel } from './ui/panel';

/**
 * Browser entry: starts the sandbox in #app (see src/app/boot.ts). The panel (src/ui) mounts into
 * the shell's #panel container once the app has started.
 */
const root = document.getElementById('app');
if (root) {
  const started = bootApp(root, window.location.search);
  if (started) mountPanel(started.app, started.shell.panel);
}
