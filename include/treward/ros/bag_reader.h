#pragma once
/// @file bag_reader.h
/// @brief Read state trajectories out of a rosbag with the rosbag C++ API (no real-time play).
///
/// Understood message types and how a message becomes one state row:
///  - `treward/State`: `data` as is. A new trajectory starts when `episode` changes or when
///    `step` goes back to 0.
///  - `std_msgs/Float64MultiArray`: `data[layout.data_offset:]`.
///  - `sensor_msgs/JointState`: positions of the configured joints (in the configured order),
///    then their velocities; joints are looked up by name in every message. Names are
///    "<joint>" and "<joint>_vel".
///  - `nav_msgs/Odometry`: the configured pose/twist fields (see parseOdometryField()).
/// Types without an episode field split into trajectories on a time gap (BagReadOptions::
/// time_gap) between consecutive messages; any type also splits on a message of
/// BagReadOptions::episode_topic. See docs/selection_ros.md.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <rosbag/bag.h>

#include "treward/core/types.h"

namespace treward::rosio {

/// Message type of the state topic.
enum class InputType {
  Auto,               ///< from the topic's type in the bag
  State,              ///< treward/State
  Float64MultiArray,  ///< std_msgs/Float64MultiArray
  JointState,         ///< sensor_msgs/JointState
  Odometry            ///< nav_msgs/Odometry
};

/// @brief Parse "auto" | "state" | "float64_multi_array" | "joint_state" | "odometry"
///        (case-insensitive; the ROS type names such as "sensor_msgs/JointState" are accepted too).
/// @throw std::invalid_argument listing the accepted names.
InputType parseInputType(const std::string& name);
/// Name as accepted by parseInputType() ("joint_state", ...).
std::string toString(InputType type);
/// ROS data type of @p type ("sensor_msgs/JointState", ...; "" for Auto).
std::string rosDataType(InputType type);

/// Which time orders and splits the messages.
enum class StampSource {
  Auto,    ///< header.stamp when every message of the topic has a non-zero one, else Receipt
  Header,  ///< header.stamp (error for types without a header)
  Receipt  ///< the time the message was written into the bag (rosbag record: arrival time)
};
/// @brief Parse "auto" | "header" | "receipt". @throw std::invalid_argument listing them.
StampSource parseStampSource(const std::string& name);
/// Name as accepted by parseStampSource().
std::string toString(StampSource source);

/// A topic of a bag.
struct BagTopic {
  std::string topic;
  std::string datatype;  ///< e.g. "sensor_msgs/JointState"
  std::size_t messages = 0;
};

/// @brief Topics of a bag, sorted by name.
/// @throw std::runtime_error naming the file when it cannot be opened as a bag.
std::vector<BagTopic> listTopics(const std::string& bag_path);

/// @brief Open @p path for reading.
/// @throw std::runtime_error naming the file; for a bag without its index (a recorder that did
///        not close it: NAME.bag.active) the message gives the `rosbag reindex` command to run.
void openBag(rosbag::Bag& bag, const std::string& path);
/// "  /a (sensor_msgs/JointState, 500 messages)\n  /b (...)" or "  (none: the bag is empty)".
std::string describeTopics(const std::vector<BagTopic>& topics);

/// One configured Odometry field: a component of the pose or the twist.
struct OdometryField {
  enum Group { Position, Orientation, Linear, Angular } group;
  int component;     ///< 0..2 for x, y, z; 3 for w (orientation only)
  std::string name;  ///< state name: "position.z", "orientation.w", "linear.x", "angular.z"
};
/// @brief Expand one field spec into components. Accepted (optionally prefixed by "pose.",
///        "pose.pose.", "twist." or "twist.twist."): "position" (x, y, z), "position.<x|y|z>",
///        "orientation" (x, y, z, w as given, no conversion), "orientation.<x|y|z|w>",
///        "linear", "linear.<x|y|z>", "angular", "angular.<x|y|z>". Position/orientation
///        cannot carry the twist prefix, linear/angular not the pose one.
/// @throw std::invalid_argument naming the spec and listing the accepted forms.
std::vector<OdometryField> parseOdometryField(const std::string& spec);
/// Fields used when none are configured: position, orientation, linear, angular (13 values).
std::vector<std::string> defaultOdometryFields();

/// How to read one topic.
struct BagReadOptions {
  std::string topic;                 ///< state topic (required)
  InputType type = InputType::Auto;  ///< must match the bag's type unless Auto
  /// JointState: joints to take, in this order; empty = the names of the first message, in
  /// its order.
  std::vector<std::string> joints;
  bool joint_velocities = true;          ///< JointState: append the velocities after the positions
  std::vector<std::string> odom_fields;  ///< Odometry: field specs; empty = defaultOdometryFields()
  /// Topic whose messages (any type) each start a new trajectory; "" = none.
  std::string episode_topic;
  /// Split when consecutive messages are more than this many seconds apart (or the time goes
  /// back by more); <= 0 disables. Not used for treward/State (it has an episode field).
  double time_gap = 0.5;
  StampSource stamp_source = StampSource::Auto;
  std::size_t max_trajectories = 0;  ///< keep the first N trajectories; 0 = all
  /// Fail with std::runtime_error when fewer trajectories are found (0 = no check).
  std::size_t min_trajectories = 0;
};

/// The trajectories read from one topic.
struct TrajectorySet {
  std::vector<StateTrajectory> trajectories;  ///< T_i x d each, in bag order
  /// State names given by the messages (JointState, Odometry); empty for State and
  /// Float64MultiArray.
  std::vector<std::string> state_names;
  std::string topic;
  std::string datatype;
  InputType type = InputType::Auto;                 ///< the resolved type
  StampSource stamp_source = StampSource::Receipt;  ///< the resolved time source
  std::vector<int64_t> episode_ids;                 ///< State: the episode field; other types: -1
  std::vector<double> start_times;                  ///< time of each trajectory's first message (s)
  /// messages that went into the trajectories as read (a robot bag's resampling and
  /// loadDemos' robot.health.demos: drop change the trajectories, not this count)
  std::size_t messages_read = 0;
  std::size_t dim() const { return trajectories.empty() ? 0 : trajectories.front().cols(); }
  /// The states (rows) of the trajectories held now.
  std::size_t states() const {
    std::size_t n = 0;
    for (const auto& t : trajectories) n += static_cast<std::size_t>(t.rows());
    return n;
  }
};

/// @brief Read @p options.topic of @p bag_path into trajectories.
///
/// Every state is checked: all must have the same dimension (> 0) and finite values.
/// @throw std::invalid_argument for bad options (no topic, bad odometry field, type given
///        that does not match the bag's).
/// @throw std::runtime_error for a bad bag, each message naming the bag and topic: cannot be
///        opened; empty bag; topic not in the bag (the message lists the bag's topics with
///        their types); unsupported message type; a JointState without a configured joint or
///        without velocities; ragged dimensions or a NaN/Inf value (naming the trajectory,
///        its step and the dimension); fewer than min_trajectories trajectories.
TrajectorySet readTrajectories(const std::string& bag_path, const BagReadOptions& options);

/// One treward/EpisodeReturn message.
struct EpisodeReturnRecord {
  uint32_t episode = 0;
  uint32_t steps = 0;
  double ground_truth_return = 0.0;
  bool terminated = false;
  double stamp = 0.0;  ///< header.stamp (s)
};

/// @brief All treward/EpisodeReturn messages of @p topic, in bag order; empty when the topic
///        is not in the bag.
/// @throw std::runtime_error if the bag cannot be opened or the topic has another type.
std::vector<EpisodeReturnRecord> readEpisodeReturns(const std::string& bag_path,
                                                    const std::string& topic);

}  // namespace treward::rosio
