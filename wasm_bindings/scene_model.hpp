// The object the JS face holds for a loaded scene: the scene as written, its model and a forward-kinematics workspace.
#pragma once

#include <emscripten/val.h>

#include <string>

#include "ikplay/arc_transforms.hpp"
#include "ikplay/forward_kinematics.hpp"
#include "ikplay/scene.hpp"
#include "js_interop.hpp"

namespace ikplay::wasm {

// Position then quaternion [x, y, z, w] of each transform, 7 numbers apiece: the layout the JS face documents.
emscripten::val packTransforms(const std::vector<Transform>& transforms);
// Column-major 4x4 matrices, 16 numbers apiece (three.js Matrix4.fromArray).
emscripten::val packMatrices(const std::vector<Transform>& transforms);
// A JS pose (typed array) as a vector, checked against the model: "<field>: expected 6 values, got 5".
std::vector<double> poseArgument(const Model& model, const emscripten::val& pose, const char* field);

struct SceneModel {
  explicit SceneModel(const std::string& json);
  // What JS `new` calls: nullptr and the CallError when the scene is refused (js_interop.hpp), so nothing leaks.
  static SceneModel* create(const std::string& json);

  emscripten::val toJson() const;
  // The targets and solver sections alone, as one object's JSON text: what a solver defaults to, without writing the
  // whole scene (about 1.3 MB of text for 10,000 links, a third of a second of the playground's setup).
  emscripten::val sectionsJson() const;
  emscripten::val describe() const;
  emscripten::val defaultPose() const;
  emscripten::val forwardKinematics(const emscripten::val& pose);
  // The scratch area's address (bytes) with room for `size` doubles: JS writes a pose there for forwardKinematicsInto.
  unsigned scratch(int size);
  // Forward kinematics of the pose in the scratch area, its frames written after it (links, then effectors, 7 numbers
  // each): one crossing, nothing allocated in JS. Returns the area's address.
  unsigned forwardKinematicsInto();
  emscripten::val interpolate(const emscripten::val& from, const emscripten::val& to, double t) const;
  // { root, attachments, articulations, arcs, frames }: packMatrices of the model's root and of arcTransforms.
  emscripten::val arcs(const emscripten::val& pose);
  // [{ kind: "push" | "pop", link }], the depth-first walk.
  emscripten::val traversalEvents() const;
  // null unless detectTwoLinkArm finds the arm for `effector`.
  emscripten::val twoLinkArm(int effector) const;
  emscripten::val twoLinkSolutions(const emscripten::val& target, int effector) const;
  // `seed` arrives as a JS number and is checked to be a 32-bit unsigned integer.
  emscripten::val sampleWorkspace(int count, double seed) const;
  emscripten::val planeNormal() const;
  emscripten::val describeModel() const;

  LiveObject live;
  Scene scene;
  Model model;
  KinematicsData data;
  ArcData arcData;
  std::vector<double> scratchArea;
  std::vector<double> scratchPose;  // forwardKinematicsInto's pose, kept to reuse its memory
};

}  // namespace ikplay::wasm
