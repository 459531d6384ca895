// The range a joint gets when the user first limits it, for the chain editor and the DH table alike. The core's
// joint-type table (`ik.jointTypes`: { name, defaultRange: [lo, hi], ... } per type) decides when the package has
// one; a package without it gets the choice from here: a full turn either way for an angle (revolute, helical),
// half a unit of travel for a length (prismatic).
const WITHOUT_TABLE = { revolute: [-Math.PI, Math.PI], helical: [-Math.PI, Math.PI], prismatic: [-0.5, 0.5] };

/** [lo, hi] for a newly limited joint of `type` ('revolute', 'prismatic', ...); throws for a type without one. */
export function defaultJointRange(ik, type) {
  const range = ik?.jointTypes ? ik.jointTypes.find((t) => t.name === type)?.defaultRange : WITHOUT_TABLE[type];
  if (!range) throw new Error(`joint.type: no default range for "${type}"`);
  return [range[0], range[1]];
}
