#pragma once
/// @file robot.h
/// @brief A robot defined by files: the `robot:` section of a task file (model, control period,
///        observation, health, resets, episode length, optional ground-truth reward, how bags
///        map onto it) and the task-file lookup by name or path.
///
/// ROS-free. The four paper tasks are four such files (config/tasks/*.yaml); a team's own robot
/// is one more, anywhere on disk. Reference: config/task_template.yaml ("robot:") and
/// docs/robots.md.
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "treward/io/task_file.h"
#include "treward/sim/model.h"

namespace YAML {
class Node;
}

namespace treward::sim {

/// An actuator the task file adds to a model that has none of its own (a URDF).
struct ActuatorSpec {
  std::string joint;            ///< the joint it drives (a hinge or slide joint of the model)
  bool position = false;        ///< false: a motor (torque = gear x ctrl); true: a position servo
  double gear = 1.0;            ///< motor gear (torque per unit of control)
  double kp = 0.0;              ///< position servo gain (> 0 for position)
  double ctrl_low = -1.0;       ///< control range
  double ctrl_high = 1.0;
};

/// Bounds on named state entries that make the robot unhealthy when left.
struct BoundSpec {
  std::vector<std::string> entries;  ///< qpos / qvel entry names; '*' and '?' match as in a shell
  std::vector<std::string> except;   ///< names (or patterns) removed from @ref entries
  double low = -std::numeric_limits<double>::infinity();
  double high = std::numeric_limits<double>::infinity();
  bool closed = false;  ///< true: low <= v <= high; false: low < v < high
};

/// One transparent ground-truth term: weight x a monomial of raw named state entries.
struct GroundTruthTerm {
  std::string monomial;  ///< e.g. "rootz", "rooty^2", "thigh_joint*thigh_joint_vel"
  double weight = 0.0;
};

/// How the bag of a robot's own topics maps onto the model (read by the ROS layer).
struct BagMapping {
  std::string joint_states = "/joint_states";  ///< sensor_msgs/JointState topic
  std::string odometry;      ///< nav_msgs/Odometry topic of the base; "" = use tf (below)
  /// A motion-capture pose topic of the base (geometry_msgs/PoseStamped or TransformStamped,
  /// in the world frame); "" = none. Velocities are differences of poses, as from tf.
  std::string base_pose;
  std::string base_pose_body;  ///< the body base_pose is the pose of; "" = the model's first joint's body
  std::string base_parent;   ///< tf frame pair of the base pose: parent (e.g. odom, world)
  std::string base_child;    ///< ... and child (the base body's frame); "" = no base from tf
  /// Joint-state names of the bag that are not the model's and are to be ignored.
  std::vector<std::string> ignore_joints;
};

/// @brief Everything that defines a task: the `robot:` section of a task file.
///
/// Names ("entries") refer to the model's coordinates: a hinge or slide joint's position is its
/// joint name and its velocity "<joint>_vel"; a free joint's pose is "<body>_x, _y, _z, _qw,
/// _qx, _qy, _qz" and its twist "<body>_vx, _vy, _vz, _wx, _wy, _wz"; a ball joint's
/// "<joint>_qw.." and "<joint>_wx..".
struct RobotSpec {
  std::string name;       ///< task name (robot.name; default: the task file's stem)
  std::string task_file;  ///< the file it was read from ("" for one built in code)
  std::string model;      ///< model file as written in the task file
  std::string model_path; ///< resolved absolute path of the model file
  /// `robot.model: param:<name>`: the ROS parameter holding the URDF (robot_description);
  /// model_path is then the file setRobotDescription() registered for it. "" = a file.
  std::string description_param;
  bool urdf = false;      ///< the model is a URDF (by extension .urdf)

  // Additions to a URDF (which carries no actuators, floor or simulation options).
  std::vector<ActuatorSpec> actuators;  ///< required for a URDF, refused for an MJCF with actuators
  bool floor = true;             ///< URDF: add a ground plane at z = 0
  double timestep = 0;           ///< URDF: simulation timestep (s); 0 = MuJoCo's 0.002
  double joint_damping = 0;      ///< URDF: damping of every joint without its own (>= 0)
  double joint_armature = 0;     ///< URDF: armature of every joint (>= 0)
  /// URDF: the root link's joint to the world, which a legged robot's URDF does not state:
  /// "fixed" (the URDF as written), "floating" (a free joint named after the root link) or
  /// "planar" (slides rootx, rootz and hinge rooty, the x-z plane).
  std::string base = "fixed";
  double base_height = 0;        ///< URDF, floating or planar base: the root link's start height (m)

  int frame_skip = 0;       ///< mj_step calls per env step (resolved from control_rate if 0)
  double control_rate = 0;  ///< Hz; 1 / (timestep x frame_skip); one of the two may be given
  int episode_steps = 1000; ///< env steps of an episode (the default of sac.max_episode_steps)

  std::vector<std::string> obs_positions;   ///< observed qpos entries; empty = default
  std::vector<std::string> obs_velocities;  ///< observed qvel entries; empty = default
  std::vector<std::string> obs_exclude;     ///< entries removed from the defaults
  double velocity_clip = 0;                 ///< > 0: observed velocities clipped to [-c, c]

  bool terminate = true;          ///< an unhealthy state ends the episode (unless options say no)
  bool require_finite = false;    ///< unhealthy when any qpos / qvel entry is NaN or Inf
  std::vector<BoundSpec> bounds;  ///< unhealthy outside any of these
  /// Expert demos in which the robot becomes unhealthy are left out wherever demos are read
  /// (`robot.health.demos: drop`; default keep): a demo that falls is not a demonstration of
  /// the task, and the learner's own episodes end at the same rule (rosio::loadDemos()).
  bool drop_unhealthy_demos = false;

  std::string reset_keyframe;         ///< "" = qpos0; else the model keyframe of this name
  double reset_noise = 0;             ///< qpos += U(-s, s); qvel += U(-s, s) or s N(0, 1)
  bool velocity_noise_normal = false; ///< true: qvel noise s N(0, 1)
  /// Share of training episodes that start from a state of the demos instead (the default of
  /// irl.expert_reset_prob; the environment itself knows no demos); < 0 = not given.
  double reset_demos = -1;

  bool has_ground_truth = false;  ///< a ground_truth: section was given
  std::string forward_body;       ///< x of this body's frame (data.xpos) gives the forward velocity
  std::string forward_entry;      ///< ... or this slide joint's qpos; neither: no forward term
  double forward_weight = 1.0;
  double ctrl_cost_weight = 0.0;
  double healthy_reward = 0.0;
  std::vector<GroundTruthTerm> terms;

  BagMapping bag;

  /// @brief Read a `robot:` section.
  /// @param robot the section
  /// @param task_file the file it came from (names in errors, base of relative model paths)
  /// @throw std::invalid_argument "<task_file>: robot.<key>: <problem>" for an unknown key, a
  ///        value out of range, a missing model key or a model file not found.
  static RobotSpec fromYaml(const YAML::Node& robot, const std::string& task_file);
};

/// @brief The robot keys that are also the defaults of run settings: `robot.episode_steps`
///        (sac.max_episode_steps) and `robot.reset.demos` (irl.expert_reset_prob). Read here for
///        RobotSpec::fromYaml() and learn::RunConfig alike; absent keys are empty.
struct RobotRunDefaults {
  std::optional<int> episode_steps;
  std::optional<double> reset_demos;
  /// @throw std::invalid_argument "robot.episode_steps: ..." / "robot.reset.demos: ..." for a
  ///        value out of range.
  static RobotRunDefaults fromYaml(const YAML::Node& robot);
};

/// @brief A task as a front end resolves it, once: the run's task, the task file its settings
///        and selection come from, that file parsed, and the robot. Every front end (the
///        `treward` commands, the nodes through rosio::resolveNodeTask()) makes one from its
///        task and task-file (config) arguments and hands its parts down.
struct ResolvedTask {
  /// The run's task: @p task, or the task file itself when the config has a `robot:` section
  /// (a robot of your own: its absolute path, or its shipped name when it is a shipped task file).
  std::string name;
  /// The task file read for the settings and the selection: the config when given, else the
  /// task's own file ("" = none).
  std::string file;
  /// That file parsed (never null; an empty TaskFile, the defaults, when there is no file).
  std::shared_ptr<const io::TaskFile> settings;
  /// The robot of `name` (null only with RobotNeed::IfAny for no task or a task without a
  /// task file: a selection from a bag alone).
  std::shared_ptr<const RobotSpec> robot;
};

/// @brief Whether @p task has a task file that defines its robot: a path (io::isFileSpec()),
///        or a name with config/tasks/<name>.yaml. A task without one has no robot: its bag
///        can only hold treward/State topics and it can only be selected on.
bool hasTaskFile(const std::string& task);

/// Whether a front end needs the task's robot: every one that simulates it does; a selection
/// (`treward select`, feature_selector, demo_replayer) runs on a task without a task file too.
enum class RobotNeed { Required, IfAny };

/// @brief Resolve a front end's task and task-file arguments (io::isFileSpec() tells a task
///        file from a task name). A config without `robot:` only changes the selection / IRL
///        settings of @p task.
/// @throw std::invalid_argument for an unknown task (with RobotNeed::Required), a config that
///        cannot be read, or a bad `robot:` section (loadRobot()).
ResolvedTask resolveTask(const std::string& task, const std::string& config, RobotNeed need = RobotNeed::Required);

/// @brief A task's short name for logs and run directories: the shipped name, or the robot's
///        name of a task file (its `robot.name`, else the file's stem).
std::string taskDisplayName(const std::string& task);

/// @brief The robot of @p task (a name or a task file path; see io::findTaskFile()), from
///        the task file's `robot:` section (io::TaskFile).
///
/// Cached per resolved path (files are read once per process).
/// @throw std::invalid_argument for an unknown task, a task file without a `robot:` section,
///        or any error of RobotSpec::fromYaml().
std::shared_ptr<const RobotSpec> loadRobot(const std::string& task);

/// @brief Compile the robot's model: the MJCF as is, or the URDF with the task file's
///        actuators, floor, base joint and options added (through MuJoCo's own MJCF export of
///        the URDF, after prepareUrdf()).
/// @throw std::runtime_error naming the file and MuJoCo's message; std::invalid_argument for an
///        actuator on an unknown joint, an MJCF that has actuators and also gets some, or a
///        collision mesh prepareUrdf() refuses.
ModelPtr compileRobotModel(const RobotSpec& spec);

/// @brief A URDF's text as treward hands it to MuJoCo: its `<visual>` elements dropped
///        (physics needs none; MuJoCo cannot read a COLLADA one), every collision mesh's
///        `filename` resolved (`package://pkg/...` through ROS_PACKAGE_PATH, `file://`, a path
///        relative to the URDF) to an absolute path, and MuJoCo's compiler told to keep those
///        paths (and, for a floating or planar base, to keep the root link a body of its own).
/// @param spec the robot (its model_path and base)
/// @param text the URDF's text
/// @param visuals_dropped set to the number of `<visual>` elements removed (may be nullptr)
/// @throw std::invalid_argument naming the URDF and the mesh: a package that is not found, a
///        missing file, or a format MuJoCo cannot read (COLLADA .dae and others; MuJoCo reads
///        STL, OBJ and MSH), with the fix; or a URDF with a `<mujoco>` element of its own.
std::string prepareUrdf(const RobotSpec& spec, const std::string& text, int* visuals_dropped = nullptr);

/// @brief Say which URDF file a task file's `robot.model: param:<name>` stands for: the nodes
///        write the parameter's text to a file and register it (rosio::fetchRobotDescription);
///        the offline CLI registers `--robot-description FILE`, or a run directory's
///        robot_description.urdf, under @p name "*" (any parameter). Call it before the task
///        file is first loaded (loadRobot() keeps what it read).
void setRobotDescription(const std::string& name, const std::string& urdf_path);
/// The file registered for parameter @p name (or under "*"); "" = none.
std::string robotDescriptionPath(const std::string& name);

/// @brief A `package://pkg/rest` URI's path: `pkg` found as a directory with a package.xml
///        naming it under ROS_PACKAGE_PATH (or one of treward's package directories for treward).
/// @throw std::invalid_argument naming the package and the directories searched.
std::string resolvePackageUri(const std::string& uri);

}  // namespace treward::sim
