// URDF to an ikplay scene: a <robot>'s links and joints as scene links named as the URDF names its links, the pose
// in the URDF's joint order (mimic joints excluded, coupled in the core), and the map between a pose and the URDF's
// joint names. Works on any W3C DOM (the browser's DOMParser, @xmldom/xmldom under Node: urdf-node.mjs,
// urdf-browser.mjs) and on robots loaded with urdf-loader, which keep the <robot> element they came from.

const TYPES = { revolute: 'revolute', continuous: 'revolute', prismatic: 'prismatic', fixed: 'fixed' };
const REFUSED = {
  floating: 'a floating joint (6 free values) has no ikplay joint type',
  planar: 'a planar joint (3 free values in a plane) has no ikplay joint type',
};

const fail = (message) => {
  throw new Error(`urdf: ${message}`);
};

const elements = (node, name) =>
  Array.from(node.childNodes ?? []).filter((c) => c.nodeType === 1 && (name === undefined || c.nodeName === name));

const only = (node, name, what) => {
  const found = elements(node, name);
  if (found.length > 1) fail(`${what} has ${found.length} <${name}> elements, at most one is allowed`);
  return found[0];
};

function numbers(text, count, what, fallback) {
  if (text === null || text === undefined || text === '') return fallback;
  const parts = text.trim().split(/\s+/);
  const values = parts.map(Number);
  if (parts.length !== count || values.some((v) => !Number.isFinite(v))) {
    fail(`${what}: must be ${count} numbers, got "${text}"`);
  }
  return values;
}

const number = (node, attribute, what, fallback) => {
  const text = node.getAttribute(attribute);
  return text === null || text === '' ? fallback : numbers(text, 1, `${what} ${attribute}`)[0];
};

/** What sceneFromURDF returns: the scene document (`scene`, also its toJSON) and the URDF's joint names for a pose. */
export class URDFScene {
  constructor(fields) {
    Object.assign(this, fields);
    Object.freeze(this);
  }

  /** The scene document, so `ik.loadScene(urdfScene)` and `JSON.stringify(urdfScene)` take the scene itself. */
  toJSON() {
    return this.scene;
  }

  /**
   * A pose (Float64Array, `jointNames` order) from URDF joint values by name (an object or a Map); joints not named
   * are 0. A mimic or fixed joint's name, or an unknown one, is an error.
   */
  poseFromJointValues(values) {
    const pose = new Float64Array(this.jointNames.length);
    const entries = values instanceof Map ? [...values] : Object.entries(values ?? {});
    for (const [name, value] of entries) {
      const i = this.jointNames.indexOf(name);
      if (i < 0) {
        const mimic = this.mimicJoints.find((m) => m.name === name);
        if (mimic) throw new Error(`values.${name}: a mimic joint follows "${mimic.joint}"; set that one instead`);
        throw new Error(`values.${name}: not a moving joint of the robot (${this.jointNames.join(', ')})`);
      }
      if (typeof value !== 'number' || !Number.isFinite(value)) {
        throw new Error(`values.${name}: must be a finite number`);
      }
      pose[i] = value;
    }
    return pose;
  }

  /** The URDF joint values of a pose by name: each pose value, and each mimic joint's multiplier * source + offset. */
  jointValuesFromPose(pose) {
    if (pose?.length !== this.jointNames.length) {
      throw new Error(`pose: expected ${this.jointNames.length} values (${this.jointNames.join(', ')})`);
    }
    const values = {};
    this.jointNames.forEach((name, i) => (values[name] = pose[i]));
    for (const m of this.mimicJoints) values[m.name] = m.multiplier * values[m.joint] + m.offset;
    return values;
  }
}

/**
 * The scene of a parsed URDF: `robot` is the <robot> element. options.effectors: link names, or { name, link,
 * offset } (default: one effector per leaf link, named as the link).
 */
export function sceneFromURDFElement(robot, options = {}) {
  if (!robot || robot.nodeName !== 'robot') fail(`the document's root must be <robot>, got <${robot?.nodeName}>`);
  const links = [];
  const linkNames = new Set();
  elements(robot, 'link').forEach((link, i) => {
    const name = link.getAttribute('name');
    if (!name) fail(`link ${i} has no name`);
    if (linkNames.has(name)) fail(`two links are named "${name}"`);
    linkNames.add(name);
    links.push(name);
  });

  const joints = elements(robot, 'joint').map((joint, i) => {
    const name = joint.getAttribute('name');
    if (!name) fail(`joint ${i} has no name`);
    const what = `joint "${name}"`;
    const urdfType = joint.getAttribute('type');
    if (REFUSED[urdfType]) fail(`${what} is ${urdfType}: ${REFUSED[urdfType]}`);
    if (!TYPES[urdfType]) fail(`${what}: unknown type "${urdfType}" (revolute, continuous, prismatic, fixed)`);
    const end = (tag) => {
      const node = only(joint, tag, what);
      const link = node?.getAttribute('link');
      if (!link) fail(`${what} needs <${tag} link="..."/>`);
      if (!linkNames.has(link)) fail(`${what}: its ${tag} "${link}" is not a link of the robot`);
      return link;
    };
    const parent = end('parent');
    const child = end('child');
    const origin = only(joint, 'origin', what);
    const entry = {
      name,
      urdfType,
      type: TYPES[urdfType],
      parent,
      child,
      xyz: numbers(origin?.getAttribute('xyz'), 3, `${what} origin xyz`, [0, 0, 0]),
      rpy: numbers(origin?.getAttribute('rpy'), 3, `${what} origin rpy`, [0, 0, 0]),
    };
    if (entry.type === 'fixed') return entry;
    const axisNode = only(joint, 'axis', what);
    entry.axis = numbers(axisNode?.getAttribute('xyz'), 3, `${what} axis xyz`, [1, 0, 0]);
    if (entry.axis.every((v) => v === 0)) fail(`${what} axis xyz: must be a non-zero vector`);
    const limit = only(joint, 'limit', what);
    if (urdfType !== 'continuous') {
      // As the URDF specification and urdfdom require: a revolute or prismatic joint states its range.
      if (!limit) fail(`${what} is ${urdfType}: it needs <limit lower="..." upper="..."/>`);
      const lower = number(limit, 'lower', `${what} limit`, 0);
      const upper = number(limit, 'upper', `${what} limit`, 0);
      if (lower > upper) fail(`${what} limit: lower ${lower} exceeds upper ${upper}`);
      entry.limits = [lower, upper];
    }
    const mimic = only(joint, 'mimic', what);
    if (mimic) {
      const source = mimic.getAttribute('joint');
      if (!source) fail(`${what} <mimic> needs joint="..."`);
      entry.mimic = {
        joint: source,
        multiplier: number(mimic, 'multiplier', `${what} mimic`, 1),
        offset: number(mimic, 'offset', `${what} mimic`, 0),
      };
    }
    return entry;
  });

  const byName = new Map();
  const parentJoint = new Map();
  for (const joint of joints) {
    if (byName.has(joint.name)) fail(`two joints are named "${joint.name}"`);
    byName.set(joint.name, joint);
    if (parentJoint.has(joint.child)) {
      fail(`link "${joint.child}" is the child of joints "${parentJoint.get(joint.child).name}" and "${joint.name}"`);
    }
    parentJoint.set(joint.child, joint);
  }
  const roots = links.filter((link) => !parentJoint.has(link));
  if (roots.length !== 1) {
    fail(
      roots.length
        ? `links ${roots.map((r) => `"${r}"`).join(', ')} have no parent joint: a URDF has one root link`
        : 'every link has a parent joint: the joints form a cycle',
    );
  }

  // A mimic joint follows a moving joint; a chain of mimics resolves to its first source (the coupling composes).
  const mimicJoints = [];
  for (const joint of joints) {
    if (!joint.mimic) continue;
    let { multiplier, offset } = joint.mimic;
    let source = byName.get(joint.mimic.joint);
    const seen = new Set([joint.name]);
    for (;;) {
      if (!source) fail(`joint "${joint.name}" mimics "${joint.mimic.joint}", which is not a joint of the robot`);
      if (source.type === 'fixed') fail(`joint "${joint.name}" mimics "${source.name}", a fixed joint`);
      if (seen.has(source.name)) fail(`joint "${joint.name}": its mimic chain comes back to "${source.name}"`);
      if (!source.mimic) break;
      seen.add(source.name);
      offset = multiplier * source.mimic.offset + offset;
      multiplier *= source.mimic.multiplier;
      source = byName.get(source.mimic.joint);
    }
    joint.coupling = { source, multiplier, offset };
    mimicJoints.push({ name: joint.name, joint: source.name, multiplier, offset });
  }

  const sceneLinks = [{ name: roots[0], parent: null }];
  for (const joint of joints) {
    const link = { name: joint.child, parent: joint.parent, origin: { xyz: joint.xyz, rpy: joint.rpy } };
    link.joint = { type: joint.type };
    if (joint.type !== 'fixed') link.joint.axis = joint.axis;
    if (joint.coupling) {
      // Its own <limit> does not bind it: the core moves it with its source, whose limits apply.
      const { source, multiplier, offset } = joint.coupling;
      link.joint.mimic = { link: source.child, multiplier, offset };
    } else if (joint.limits) {
      link.joint.limits = joint.limits;
    }
    sceneLinks.push(link);
  }

  const hasChild = new Set(joints.map((j) => j.parent));
  const effectors = (options.effectors ?? links.filter((l) => !hasChild.has(l))).map((e, i) => {
    const spec = typeof e === 'string' ? { name: e, link: e } : { ...e };
    if (typeof spec.link !== 'string' || !linkNames.has(spec.link)) {
      throw new Error(`options.effectors[${i}]: ${JSON.stringify(spec.link)} is not a link of the robot`);
    }
    spec.name ??= spec.link;
    spec.offset = spec.offset ? Array.from(spec.offset) : [0, 0, 0];
    return spec;
  });

  const moving = joints.filter((j) => j.type !== 'fixed' && !j.coupling);
  return new URDFScene({
    robotName: robot.getAttribute('name') ?? '',
    scene: {
      format: 'ikplay-scene',
      version: 1,
      name: robot.getAttribute('name') || 'urdf',
      links: sceneLinks,
      effectors,
    },
    jointNames: moving.map((j) => j.name),
    jointLinks: moving.map((j) => j.child),
    mimicJoints,
    linkNames: links,
  });
}

/** A DOM parser's document to its <robot> element, with the parser's complaint as a clear error. */
export function robotElement(document) {
  const error = document.getElementsByTagName('parsererror')[0];
  if (error) fail(`invalid XML: ${error.textContent.trim().split('\n')[0]}`);
  return document.documentElement;
}

/** The scene of a robot loaded with urdf-loader (which keeps its <robot> element as `urdfRobotNode`). */
export function sceneFromURDFRobot(robot, options) {
  if (!robot?.isURDFRobot || !robot.urdfRobotNode) throw new Error('robot: must be a robot loaded with urdf-loader');
  return sceneFromURDFElement(robot.urdfRobotNode, options);
}

/**
 * Sets a urdf-loader robot's joints to an ikplay pose of its scene (the moving joints in the URDF's order, mimic
 * joints excluded: urdf-loader moves them with their sources).
 */
export function applyToURDFRobot(robot, pose) {
  if (!robot?.isURDFRobot) throw new Error('robot: must be a robot loaded with urdf-loader');
  const names = Object.values(robot.joints)
    .filter((j) => j.jointType !== 'fixed' && !j.mimicJoint)
    .map((j) => j.name);
  if (pose?.length !== names.length) throw new Error(`pose: expected ${names.length} values (${names.join(', ')})`);
  names.forEach((name, i) => robot.setJointValue(name, pose[i]));
}
