// The joint types as the page offers and reads them: the core's registry (`ik.jointTypes`: name, values, angular,
// periodic, defaultRange, parameters) and the scene format's two complex joints, which the core expands into
// one-DOF joints of registry types (and records in scene.complexJoints). Menus, badges, DOF counts, units and
// ranges come from here, so a joint type added to the core appears in the page without a change to it.
import { defaultJointRange } from './default-joint-range.js';

/** The complex joints a scene link may declare: their DOF and the keys of their axis fields (none: x, y, z). */
const COMPLEX_JOINTS = {
  spherical: { values: 3, axes: [] },
  universal: { values: 2, axes: ['axis', 'axis2'] },
};

/** The registry's entry for `name` (a type the core builds: never spherical or universal). */
export function jointType(ik, name) {
  const type = ik.jointTypes.find((t) => t.name === name);
  if (!type) throw new Error(`joint.type: "${name}" is not in the core's joint-type registry`);
  return type;
}

// Per package instance: the tree's rows ask once per link.
const declarable = new WeakMap();

/**
 * Every type a scene link may declare, registry order first: { name, values (DOF), axes (the joint keys holding its
 * axes), parameters (its other keys, e.g. helical's pitch), complex, badge (one letter) }.
 */
export function declarableJointTypes(ik) {
  let types = declarable.get(ik);
  if (types) return types;
  const entry = (name, values, axes, parameters, complex) =>
    Object.freeze({ name, values, axes, parameters, complex, badge: name[0].toUpperCase() });
  types = Object.freeze([
    ...ik.jointTypes.map((t) => entry(t.name, t.values, t.values ? ['axis'] : [], t.parameters, false)),
    ...Object.entries(COMPLEX_JOINTS).map(([name, c]) => entry(name, c.values, c.axes, [], true)),
  ]);
  declarable.set(ik, types);
  return types;
}

/** The declarable type named `name`, or undefined. */
export const declarableJointType = (ik, name) => declarableJointTypes(ik).find((t) => t.name === name);

/** The unit suffix of a value of a joint of registry type `name`: " rad" for angles, none for lengths. */
export const valueUnit = (ik, name) => (jointType(ik, name).angular ? ' rad' : '');

/** The range a slider or a random pose offers for a scene joint ({ type, limits }): its limits, else its type's. */
export const jointRange = (ik, joint) => joint.limits ?? defaultJointRange(ik, joint.type);
