// Saving and loading the scene JSON as a file, and sharing it as a link.
import { urlFor } from './url-state.js';

/** The document with the shown pose written into the joints' values (link scenes), ready to save. */
export function documentWithPose(app) {
  const doc = structuredClone(app.doc);
  if (doc.links) {
    for (const link of app.scene.links) {
      const k = doc.links.findIndex((l) => l.name === link.name);
      if (k >= 0 && link.joint.poseIndex >= 0) doc.links[k].joint.value = +app.pose[link.joint.poseIndex].toFixed(6);
    }
  }
  return doc;
}

export function saveFile(app) {
  const doc = documentWithPose(app);
  const blob = new Blob([`${JSON.stringify(doc, null, 2)}\n`], { type: 'application/json' });
  const a = document.createElement('a');
  a.href = URL.createObjectURL(blob);
  a.download = `${(doc.name || 'scene').replace(/[^\w-]+/g, '-')}.json`;
  a.click();
  setTimeout(() => URL.revokeObjectURL(a.href), 1000);
}

/** Opens a file picker; loads the chosen scene; `onError(message)` when it does not load. */
export function openFile(app, onError) {
  const input = document.createElement('input');
  input.type = 'file';
  input.accept = 'application/json,.json';
  input.onchange = async () => {
    const file = input.files?.[0];
    if (!file) return;
    try {
      app.loadDocument(JSON.parse(await file.text()), { frame: true });
    } catch (error) {
      onError(`${file.name}: ${error.message}`);
    }
  };
  input.click();
}

export async function shareLink(app) {
  const url = urlFor(app.shareState());
  history.replaceState(null, '', url);
  try {
    await navigator.clipboard.writeText(url);
    return 'Link copied to the clipboard';
  } catch {
    return 'Link is in the address bar';
  }
}
