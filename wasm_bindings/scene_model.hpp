// The object the JS face holds for a loaded scene (by its address): the scene as written, its model and a
// forward-kinematics workspace.
#pragma once

#include <string>
#include <vector>

#include "ikplay/arc_transforms.hpp"
#include "ikplay/forward_kinematics.hpp"
#include "ikplay/scene.hpp"
#include "js_interop.hpp"

namespace ikplay::wasm {

// A pose from JS (the address and count of its doubles), checked against the model: "<field>: expected 6 values, got
// 5".
std::vector<double> poseArgument(const Model& model, const double* values, int count, const char* field);

struct SceneModel {
  explicit SceneModel(const std::string& json);

  LiveObject live;
  Scene scene;
  Model model;
  KinematicsData data;
  ArcData arcData;
  // JS writes a pose here for ikplay_scene_forward_kinematics_into, which writes the frames after it.
  std::vector<double> scratchArea;
  std::vector<double> scratchPose;  // forwardKinematicsInto's pose, kept to reuse its memory
};

}  // namespace ikplay::wasm
