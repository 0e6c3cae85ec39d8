#pragma once
// Task files: a Scene as YAML under tasks/. The loader validates everything and names the file and key at fault.
//
// Format (poses are {position: [x, y, z], rpy: [roll, pitch, yaw]} or {position, quaternion: [x, y, z, w]}):
//   id: grocery/knife_cashier           # required
//   frame_id: base                      # required: the planning chain's base link
//   robot: baxter                       # required
//   arm: right
//   environment: checkout_a             # required: tag for generalisation splits
//   category: human_centric             # manipulation_centric | environment_centric | human_centric
//   activity: pick_place                # pick_place | pour | insert
//   joint_names: [right_s0, ...]        # required, chain order
//   start: [0.1, -0.5, ...]             # required, one per joint
//   goal: {position: [...], rpy: [...]} # goal pose of the held object's centre
//   held_object:
//     name: knife
//     type: knife
//     shape: {type: box, dimensions: [0.25, 0.03, 0.02]}   # box sizes | cylinder [radius, length] | sphere [radius]
//     attributes: [sharp]
//     grasp: {position: [0, 0, 0.06], rpy: [0, 0, 0]}       # object centre in the tool frame
//   objects:
//     - {id: counter, type: table, shape: {...}, pose: {...}, attributes: [], table: true}
//     - {id: cashier, type: human, shape: {...}, pose: {...}, attributes: [human], human: true}

#include <map>
#include <string>

#include "coactive_core/scene.h"
#include "coactive_core/status.h"

namespace coactive {

/// Parses a scene from YAML text; `source` (a file name) prefixes every error message.
Result<Scene> parseSceneYaml(const std::string& text, const std::string& source);
/// Reads and parses a task file.
Result<Scene> loadSceneFile(const std::string& path);
/// The mapping under `key` of a YAML file as name -> number (e.g. a robot's acceleration_limits), with the task
/// files' checks: duplicate keys, numbers only, finite; errors name the file and the key.
/// With required = false an absent key gives an empty mapping.
Result<std::map<std::string, double>> loadNamedNumbers(const std::string& path, const std::string& key,
                                                       bool required = true);
/// The same for a mapping of names to strings (e.g. a robot config's arm_links).
Result<std::map<std::string, std::string>> loadNamedStrings(const std::string& path, const std::string& key,
                                                            bool required = true);
/// kInvalidArgument naming the file and the key when the file's top-level mapping has a key not in `allowed`.
Status checkTopLevelKeys(const std::string& path, const std::vector<std::string>& allowed);
/// Writes a scene in the format above (round-trips through parseSceneYaml).
std::string sceneToYaml(const Scene& scene);

}  // namespace coactive
