// URDF import (urdf.mjs): re-exported by index.d.ts.
import type { SceneJson, Vec3 } from './index.js';

/** A mimic joint of the URDF: its value is multiplier * (the value of `joint`) + offset; `joint` is never a mimic. */
export interface URDFMimicJoint {
  name: string;
  joint: string;
  multiplier: number;
  offset: number;
}

export interface URDFSceneOptions {
  /** Effectors: link names, or { name, link, offset }. Default: one per leaf link, named as the link. */
  effectors?: (string | { name?: string; link: string; offset?: Vec3 })[];
}

/**
 * What sceneFromURDF returns: the scene (`scene`; `toJSON()` returns it, so `ik.loadScene(urdfScene.scene)` or
 * `JSON.stringify(urdfScene)` gives the scene) with the robot's names. Scene links are the URDF's links, named as
 * there; the pose holds the moving joints (revolute, continuous, prismatic) in the URDF's document order, mimic
 * joints excluded (the core moves them with their sources; their own <limit> does not bind them).
 */
export declare class URDFScene {
  readonly robotName: string;
  readonly scene: SceneJson;
  /** The URDF joint name of each pose value. */
  readonly jointNames: string[];
  /** The scene link each pose value moves (the joint's child link). */
  readonly jointLinks: string[];
  readonly mimicJoints: URDFMimicJoint[];
  /** Every link of the URDF, in document order. */
  readonly linkNames: string[];
  toJSON(): SceneJson;
  /** A pose from joint values by URDF name (joints not named are 0); mimic, fixed or unknown names throw. */
  poseFromJointValues(values: Record<string, number> | Map<string, number>): Float64Array;
  /** Every moving joint's value by URDF name, mimic joints included (computed from their sources). */
  jointValuesFromPose(pose: ArrayLike<number>): Record<string, number>;
}

/**
 * The scene of a URDF document (text). Revolute, continuous, prismatic, fixed and mimic joints; floating and planar
 * joints, bad numbers, unknown links, cycles and more than one root are Errors naming the joint or link.
 */
export declare function sceneFromURDF(xmlText: string, options?: URDFSceneOptions): URDFScene;

/** A robot loaded with urdf-loader (its URDFRobot), as far as these functions read it. */
export interface URDFLoaderRobot {
  isURDFRobot: true;
  urdfRobotNode: unknown;
  joints: Record<string, { name: string; jointType: string; mimicJoint?: string | null }>;
  setJointValue(name: string, ...values: number[]): boolean;
}

/** The scene of a robot urdf-loader loaded (from the <robot> element it keeps): the same as sceneFromURDF's. */
export declare function sceneFromURDFRobot(robot: URDFLoaderRobot, options?: URDFSceneOptions): URDFScene;
/** Sets the robot's joints to a pose of its scene (urdf-loader moves the mimic joints with their sources). */
export declare function applyToURDFRobot(robot: URDFLoaderRobot, pose: ArrayLike<number>): void;
