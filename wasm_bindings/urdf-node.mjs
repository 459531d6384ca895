// URDF import under Node: @xmldom/xmldom parses the text (Node has no DOMParser of its own).
import { DOMParser } from '@xmldom/xmldom';
import { robotElement, sceneFromURDFElement } from './urdf.mjs';

export { URDFScene, sceneFromURDFRobot, applyToURDFRobot } from './urdf.mjs';

/** The ikplay scene of a URDF document's text (see URDFScene); throws an Error naming what is wrong. */
export function sceneFromURDF(xmlText, options) {
  if (typeof xmlText !== 'string') throw new Error('urdf: must be the URDF document as text');
  let document;
  try {
    document = new DOMParser({
      onError(level, message) {
        if (level !== 'warning') throw new Error(message);
      },
    }).parseFromString(xmlText, 'text/xml');
  } catch (error) {
    throw new Error(`urdf: invalid XML: ${String(error.message).split('\n')[0].trim()}`);
  }
  return sceneFromURDFElement(robotElement(document), options);
}
