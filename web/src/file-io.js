// Saving and loading the scene JSON as a file (or opening a URDF), and sharing it as a link.
import { writeUrlStateNow } from './url-state.js';
import { loadOutsideDocument } from './page-start.js';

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

/**
 * Loads what was opened or dropped: a scene (.json; a big one behind a notice in `container`, the view, and in
 * slices, as from a link), or a URDF with the mesh files it names beside it (drawn by `robots`, a URDFRobotView).
 * `notify(message, kind)` reports errors and how a URDF is drawn.
 */
export async function openFiles(app, robots, files, notify, container = null) {
  const urdf = files.find((f) => /\.urdf$/i.test(f.name));
  const file = urdf ?? files[0];
  if (!file) return;
  try {
    if (!urdf) {
      const doc = JSON.parse(await file.text());
      await loadOutsideDocument(app, container, doc, (n) => `${file.name}, a ${n}-link scene`);
      return;
    }
    const { meshes, missing } = await robots.open(urdf, files);
    if (!meshes && missing.length) {
      notify(`${urdf.name}: drawn as bones; open its mesh files with it to see them (${missing.join(', ')})`, 'info');
    }
  } catch (error) {
    notify(`${file.name}: ${error.message}`, 'error');
  }
}

/** Opens a file picker for a scene, or a URDF with its mesh files (select them together); see openFiles. */
export function openFile(app, robots, notify, container = null) {
  const input = document.createElement('input');
  input.type = 'file';
  input.multiple = true;
  input.accept = 'application/json,.json,.urdf,.stl,.dae,.obj,.glb,.gltf';
  input.onchange = () => openFiles(app, robots, [...(input.files ?? [])], notify, container);
  input.click();
}

/** Files dropped on `element` open as with the Open button. */
export function acceptDrops(element, app, robots, notify, container = null) {
  element.addEventListener('dragover', (e) => {
    if (e.dataTransfer?.types.includes('Files')) e.preventDefault();
  });
  element.addEventListener('drop', (e) => {
    if (!e.dataTransfer?.files.length) return;
    e.preventDefault();
    openFiles(app, robots, [...e.dataTransfer.files], notify, container);
  });
}

export async function shareLink(app) {
  const url = writeUrlStateNow(app.shareState());
  try {
    await navigator.clipboard.writeText(url);
    return 'Link copied to the clipboard';
  } catch {
    return 'Link is in the address bar';
  }
}
