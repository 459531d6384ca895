// The helical joint's glyph: a threaded rod along +y (a helix tube wound round a thin core), centred on the origin,
// whose thread turns the way the screw does (right-handed for a positive pitch: turning positively about +y
// advances along +y).
import * as THREE from 'three';
import { mergeGeometries } from 'three/addons/utils/BufferGeometryUtils.js';

class Helix extends THREE.Curve {
  constructor(radius, length, turns, hand) {
    super();
    Object.assign(this, { radius, length, turns, hand });
  }

  getPoint(t, target = new THREE.Vector3()) {
    const a = 2 * Math.PI * this.turns * t;
    // A positive turn about +y takes x towards -z, so a right-handed thread has z = -r sin(a) as y rises.
    return target.set(this.radius * Math.cos(a), (t - 0.5) * this.length, -this.hand * this.radius * Math.sin(a));
  }
}

/**
 * One geometry for the thread and its core: `radius` of the thread's centre line, `length` along y, `turns` of
 * thread, `tube` its thickness (radius), `hand` +1 (right-handed) or -1.
 */
export function screwGeometry({ radius, length, turns, tube, hand }) {
  const thread = new THREE.TubeGeometry(new Helix(radius, length, turns, hand), Math.ceil(turns * 24), tube, 6);
  const core = new THREE.CylinderGeometry(radius * 0.85, radius * 0.85, length, 16, 1);
  const merged = mergeGeometries([thread, core]);
  thread.dispose();
  core.dispose();
  return merged;
}
