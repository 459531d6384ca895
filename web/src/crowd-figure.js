// Many copies of one arm drawn with two InstancedMeshes (the links as cylinders between consecutive frame origins,
// the targets as small spheres): one draw call each, whatever the number of arms.
import * as THREE from 'three';

const LINK_COLOR = 0x4fa3ff;
const TARGET_COLOR = 0xff4f8b;

export class CrowdFigure extends THREE.Group {
  /** `arms` arms of `segments` links each, standing at `bases` (xyz per arm); sizes in scene units. */
  constructor(arms, segments, bases, { radius = 0.045, targetRadius = 0.06 } = {}) {
    super();
    Object.assign(this, { arms, segments, bases, radius });
    // A unit cylinder along y from 0 to 1, so an instance's matrix is [r·u, p1 − p0, r·w, p0].
    const link = new THREE.CylinderGeometry(1, 1, 1, 8, 1).translate(0, 0.5, 0);
    this.links = new THREE.InstancedMesh(link, new THREE.MeshStandardMaterial({ color: LINK_COLOR }), arms * segments);
    this.targets = new THREE.InstancedMesh(
      new THREE.SphereGeometry(targetRadius, 10, 8),
      new THREE.MeshBasicMaterial({ color: TARGET_COLOR }),
      arms,
    );
    for (const mesh of [this.links, this.targets]) {
      mesh.instanceMatrix.setUsage(THREE.DynamicDrawUsage);
      mesh.frustumCulled = false;
      this.add(mesh);
    }
  }

  /**
   * Arms [begin, begin + count): `points` holds segments + 1 points per arm (xyz, in the arm's own frame; the first is
   * its base link's origin), `targets` one point per arm.
   */
  update(begin, count, points, targets) {
    const m = this.links.instanceMatrix.array;
    const t = this.targets.instanceMatrix.array;
    const r = this.radius;
    const per = this.segments + 1;
    for (let k = 0; k < count; k++) {
      const arm = begin + k;
      const [bx, by, bz] = this.bases[arm];
      for (let s = 0; s < this.segments; s++) {
        const a = 3 * (k * per + s);
        const [x0, y0, z0] = [points[a], points[a + 1], points[a + 2]];
        const [dx, dy, dz] = [points[a + 3] - x0, points[a + 4] - y0, points[a + 5] - z0];
        // Two unit vectors perpendicular to the segment (any pair; a zero-length segment draws as nothing).
        const len = Math.hypot(dx, dy, dz) || 1;
        let [ux, uy, uz] = Math.abs(dz) < 0.9 * len ? [dy, -dx, 0] : [0, dz, -dy];
        const un = Math.hypot(ux, uy, uz) || 1;
        [ux, uy, uz] = [ux / un, uy / un, uz / un];
        // w = u × d / |d|, so that (u, d, w) is right-handed.
        const [wx, wy, wz] = [(uy * dz - uz * dy) / len, (uz * dx - ux * dz) / len, (ux * dy - uy * dx) / len];
        const o = 16 * (arm * this.segments + s);
        m.set([r * ux, r * uy, r * uz, 0, dx, dy, dz, 0, r * wx, r * wy, r * wz, 0, bx + x0, by + y0, bz + z0, 1], o);
      }
      const q = 3 * k;
      t.set(
        [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, bx + targets[q], by + targets[q + 1], bz + targets[q + 2], 1],
        16 * arm,
      );
    }
    this.links.instanceMatrix.needsUpdate = true;
    this.targets.instanceMatrix.needsUpdate = true;
  }

  dispose() {
    for (const mesh of [this.links, this.targets]) {
      mesh.geometry.dispose();
      mesh.material.dispose();
      mesh.dispose();
    }
  }
}
