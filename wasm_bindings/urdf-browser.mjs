// URDF import in browsers (and Web Workers with a DOMParser): the platform's own XML parser.
import { robotElement, sceneFromURDFElement } from './urdf.mjs';

export { URDFScene, sceneFromURDFRobot, applyToURDFRobot } from './urdf.mjs';

/** The ikplay scene of a URDF document's text (see URDFScene); throws an Error naming what is wrong. */
export function sceneFromURDF(xmlText, options) {
  if (typeof xmlText !== 'string') throw new Error('urdf: must be the URDF document as text');
  if (typeof DOMParser !== 'function') throw new Error('urdf: this environment has no DOMParser to read XML with');
  return sceneFromURDFElement(robotElement(new DOMParser().parseFromString(xmlText, 'text/xml')), options);
}
