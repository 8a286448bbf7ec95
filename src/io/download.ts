/**
 * Offers a Blob as a file download through a temporary object URL and an <a download> click;
 * the URL is revoked shortly after. Browser only (thin DOM code).
 */
export function downloadBlob(blob: Blob, filename: string, doc: Document = document): void {
  const url = URL.createObjectURL(blob);
  const a = doc.createElement('a');
  a.href = url;
  a.download = filename;
  a.rel = 'noopener';
  a.style.display = 'none';
  doc.body.appendChild(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 30_000);
}

/** A file name stem for exports: `idle-gaze-<scene>-seed<seed>`, restricted to safe characters. */
export function exportStem(scene: string, seed: number): string {
  return `idle-gaze-${scene.replace(/[^a-z0-9_-]/gi, '_')}-seed${seed}`;
}
