/// @file robot.cpp
/// @brief The `robot:` section of a task file, the task-file lookup and the model compiler
///        (MJCF as is; URDF with the task file's actuators, floor and options added).
#include "treward/sim/robot.h"

#include <dirent.h>
#include <sys/stat.h>
#include <unistd.h>

#include <climits>
#include <cstdlib>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "treward/core/strings.h"
#include "treward/io/config.h"
#include "treward/io/files.h"
#include "treward/io/package_paths.h"
#include "treward/io/task_file.h"

namespace treward::sim {
namespace config = io::config;
namespace {

bool isDir(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

std::string readText(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error("cannot read " + path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

std::string dirOf(const std::string& path) {
  const auto slash = path.rfind('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  std::istringstream is(s);
  while (std::getline(is, cur, sep)) out.push_back(cur);
  return out;
}

/// The <name> of dir/package.xml, "" when there is none.
std::string packageName(const std::string& dir) {
  std::ifstream f(dir + "/package.xml");
  if (!f) return "";
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string xml = ss.str();
  const auto open = xml.find("<name>");
  const auto close = xml.find("</name>", open);
  if (open == std::string::npos || close == std::string::npos) return "";
  return trim(xml.substr(open + 6, close - open - 6));
}

/// Depth-limited search for a package directory named @p pkg under @p dir (rospack's crawl).
std::string findPackageUnder(const std::string& dir, const std::string& pkg, int depth) {
  if (packageName(dir) == pkg) return dir;
  if (depth <= 0 || io::isRegularFile(dir + "/package.xml") || io::isRegularFile(dir + "/CATKIN_IGNORE")) return "";
  DIR* d = ::opendir(dir.c_str());
  if (!d) return "";
  std::vector<std::string> subdirs;
  while (const dirent* e = ::readdir(d)) {
    const std::string n = e->d_name;
    if (n.empty() || n[0] == '.') continue;
    if (isDir(dir + "/" + n)) subdirs.push_back(dir + "/" + n);
  }
  ::closedir(d);
  std::sort(subdirs.begin(), subdirs.end());
  for (const auto& s : subdirs) {
    std::string found = findPackageUnder(s, pkg, depth - 1);
    if (!found.empty()) return found;
  }
  return "";
}

std::string fmt(double v) { return config::numberText(v); }

// ---- reading the section ----------------------------------------------------------------

ActuatorSpec readActuator(const YAML::Node& n, const std::string& where) {
  config::checkKeys(n, where, {"joint", "type", "gear", "kp", "ctrl_range"});
  ActuatorSpec a;
  a.joint = config::readString(config::require(n, "joint", where), where + ".joint");
  if (n["type"]) {
    const std::string t = config::readString(n["type"], where + ".type");
    if (t == "position") a.position = true;
    else if (t != "motor") config::fail(where + ".type", "expected motor or position, got '" + t + "'");
  }
  if (n["gear"]) a.gear = config::readNumber(n["gear"], where + ".gear", 1e-12);
  if (n["kp"]) a.kp = config::readNumber(n["kp"], where + ".kp", 0.0);
  if (a.position && !(a.kp > 0)) config::fail(where + ".kp", "a position actuator needs kp > 0");
  if (n["ctrl_range"]) {
    const auto r = config::readNumbers(n["ctrl_range"], where + ".ctrl_range");
    if (r.size() != 2 || !(r[0] < r[1]))
      config::fail(where + ".ctrl_range", "expected [low, high] with low < high");
    a.ctrl_low = r[0];
    a.ctrl_high = r[1];
  }
  return a;
}

BoundSpec readBound(const YAML::Node& n, const std::string& where) {
  config::checkKeys(n, where, {"entries", "except", "low", "high", "closed"});
  BoundSpec b;
  const YAML::Node e = config::require(n, "entries", where);
  b.entries = e.IsScalar() ? std::vector<std::string>{config::readString(e, where + ".entries")}
                           : config::readStrings(e, where + ".entries");
  if (b.entries.empty()) config::fail(where + ".entries", "expected at least one name");
  b.except = config::readStrings(n["except"], where + ".except");
  if (n["low"]) b.low = config::readNumber(n["low"], where + ".low");
  if (n["high"]) b.high = config::readNumber(n["high"], where + ".high");
  if (n["closed"]) b.closed = config::readBool(n["closed"], where + ".closed");
  if (!n["low"] && !n["high"]) config::fail(where, "give low, high or both");
  if (!(b.low < b.high) && !(b.closed && b.low == b.high)) config::fail(where, "low must be below high");
  return b;
}

void readModelSection(const YAML::Node& r, const std::string& task_file, RobotSpec& s) {
  s.model = config::readString(config::require(r, "model", "robot"), "robot.model");
  if (s.model.empty()) config::fail("robot.model", "expected a file name");
  const std::string base = dirOf(io::absolutePath(task_file));
  std::vector<std::string> tried;
  auto accept = [&](const std::string& p) {
    tried.push_back(p);
    if (!io::isRegularFile(p)) return false;
    s.model_path = std::filesystem::path(p).lexically_normal().string();  // "config/../urdf/x" -> "urdf/x"
    return true;
  };
  if (s.model.rfind("param:", 0) == 0) {
    s.description_param = s.model.substr(6);
    const std::string file = robotDescriptionPath(s.description_param);
    if (file.empty())
      config::fail("robot.model", "'" + s.model + "' is the URDF on the ROS parameter '" + s.description_param +
                                      "': the nodes read it from the parameter server; the offline treward "
                                      "needs --robot-description FILE (a run directory keeps the URDF it learned "
                                      "with as robot_description.urdf, and evaluate --run reads it)");
    if (!accept(file)) config::fail("robot.model", "'" + s.model + "': the registered file " + file + " is not readable");
    s.urdf = true;
    return;
  }
  if (s.model.rfind("package://", 0) == 0) {
    accept(resolvePackageUri(s.model));
  } else if (s.model.front() == '/') {
    accept(s.model);
  } else if (!accept(base + "/" + s.model)) {
    try {
      s.model_path = findModelFile(s.model);
    } catch (const std::runtime_error& e) {
      tried.emplace_back(std::string("the model search path: ") + e.what());
    }
  }
  if (s.model_path.empty())
    config::fail("robot.model", "'" + s.model + "' not found; tried " + core::join(tried, "; "));
  s.urdf = core::endsWith(core::lower(s.model_path), ".urdf");
}

}  // namespace

RobotRunDefaults RobotRunDefaults::fromYaml(const YAML::Node& robot) {
  RobotRunDefaults d;
  if (!robot || !robot.IsMap()) return d;
  if (robot["episode_steps"]) d.episode_steps = config::readInt(robot["episode_steps"], "robot.episode_steps", 1);
  if (const YAML::Node z = robot["reset"]; z && z.IsMap() && z["demos"])
    d.reset_demos = config::readNumber(z["demos"], "robot.reset.demos", 0.0, 1.0);
  return d;
}

RobotSpec RobotSpec::fromYaml(const YAML::Node& r, const std::string& task_file) {
  return config::withFile(task_file, [&] {
    config::requireMap(r, "robot");
    config::checkKeys(r, "robot",
                      {"name", "model", "urdf", "frame_skip", "control_rate", "episode_steps", "observation",
                       "health", "reset", "ground_truth", "bag"});
    RobotSpec s;
    s.task_file = task_file;
    std::string stem = task_file.substr(task_file.rfind('/') == std::string::npos ? 0 : task_file.rfind('/') + 1);
    for (const char* ext : {".yaml", ".yml"})
      if (core::endsWith(stem, ext)) stem.resize(stem.size() - std::string(ext).size());
    s.name = r["name"] ? config::readString(r["name"], "robot.name") : "";
    if (s.name.empty()) s.name = stem;
    readModelSection(r, task_file, s);

    if (const YAML::Node u = r["urdf"]) {
      config::checkKeys(u, "robot.urdf",
                        {"actuators", "floor", "timestep", "joint_damping", "joint_armature", "base", "base_height"});
      if (u["base"]) {
        s.base = config::readString(u["base"], "robot.urdf.base");
        if (s.base != "fixed" && s.base != "floating" && s.base != "planar")
          config::fail("robot.urdf.base", "'" + s.base + "' is not fixed, floating or planar");
      }
      if (u["base_height"]) s.base_height = config::readNumber(u["base_height"], "robot.urdf.base_height", 0.0, 1000.0);
      if (const YAML::Node acts = u["actuators"]) {
        if (!acts.IsSequence()) config::fail("robot.urdf.actuators", "expected a list");
        for (std::size_t i = 0; i < acts.size(); ++i)
          s.actuators.push_back(readActuator(acts[i], "robot.urdf.actuators[" + std::to_string(i) + "]"));
      }
      if (u["floor"]) s.floor = config::readBool(u["floor"], "robot.urdf.floor");
      if (u["timestep"]) s.timestep = config::readNumber(u["timestep"], "robot.urdf.timestep", 0.0, 1.0);
      if (u["joint_damping"]) s.joint_damping = config::readNumber(u["joint_damping"], "robot.urdf.joint_damping", 0.0);
      if (u["joint_armature"])
        s.joint_armature = config::readNumber(u["joint_armature"], "robot.urdf.joint_armature", 0.0);
    }
    if (!s.urdf && s.base != "fixed")
      config::fail("robot.urdf.base", "a base joint is added to a URDF only; an MJCF states its own ('" + s.model + "')");
    if (s.urdf && s.actuators.empty())
      config::fail("robot.urdf.actuators",
                   "the model '" + s.model + "' is a URDF, which declares no actuators: list the driven joints "
                   "(e.g. actuators: [{joint: hip, gear: 30, ctrl_range: [-1, 1]}])");

    if (r["frame_skip"] && r["control_rate"])
      config::fail("robot", "give frame_skip or control_rate, not both");
    if (r["frame_skip"]) s.frame_skip = config::readInt(r["frame_skip"], "robot.frame_skip", 1, 100000);
    if (r["control_rate"]) s.control_rate = config::readNumber(r["control_rate"], "robot.control_rate", 1e-6);
    if (!r["frame_skip"] && !r["control_rate"]) s.frame_skip = 1;
    const RobotRunDefaults run = RobotRunDefaults::fromYaml(r);
    if (run.episode_steps) s.episode_steps = *run.episode_steps;

    if (const YAML::Node o = r["observation"]) {
      config::checkKeys(o, "robot.observation", {"positions", "velocities", "exclude", "velocity_clip"});
      s.obs_positions = config::readStrings(o["positions"], "robot.observation.positions");
      s.obs_velocities = config::readStrings(o["velocities"], "robot.observation.velocities");
      s.obs_exclude = config::readStrings(o["exclude"], "robot.observation.exclude");
      if (o["velocity_clip"]) s.velocity_clip = config::readNumber(o["velocity_clip"], "robot.observation.velocity_clip", 0.0);
    }
    if (const YAML::Node h = r["health"]) {
      config::checkKeys(h, "robot.health", {"terminate", "finite", "bounds", "demos"});
      if (h["terminate"]) s.terminate = config::readBool(h["terminate"], "robot.health.terminate");
      if (h["demos"]) {
        const std::string d = config::readString(h["demos"], "robot.health.demos");
        if (d != "keep" && d != "drop")
          config::fail("robot.health.demos", "expects keep or drop, got '" + d + "'");
        s.drop_unhealthy_demos = d == "drop";
      }
      if (h["finite"]) s.require_finite = config::readBool(h["finite"], "robot.health.finite");
      if (const YAML::Node b = h["bounds"]) {
        if (!b.IsSequence()) config::fail("robot.health.bounds", "expected a list");
        for (std::size_t i = 0; i < b.size(); ++i)
          s.bounds.push_back(readBound(b[i], "robot.health.bounds[" + std::to_string(i) + "]"));
      }
    }
    if (const YAML::Node z = r["reset"]) {
      config::checkKeys(z, "robot.reset", {"keyframe", "noise", "velocity_noise", "demos"});
      if (run.reset_demos) s.reset_demos = *run.reset_demos;
      if (z["keyframe"]) s.reset_keyframe = config::readString(z["keyframe"], "robot.reset.keyframe");
      if (z["noise"]) s.reset_noise = config::readNumber(z["noise"], "robot.reset.noise", 0.0);
      if (z["velocity_noise"]) {
        const std::string v = config::readString(z["velocity_noise"], "robot.reset.velocity_noise");
        if (v == "normal") s.velocity_noise_normal = true;
        else if (v != "uniform") config::fail("robot.reset.velocity_noise", "expected uniform or normal, got '" + v + "'");
      }
    }
    if (const YAML::Node g = r["ground_truth"]) {
      config::checkKeys(g, "robot.ground_truth", {"forward", "forward_weight", "ctrl_cost_weight", "healthy_reward", "terms"});
      s.has_ground_truth = true;
      if (const YAML::Node f = g["forward"]; f && !(f.IsMap() && f.size() == 0)) {
        config::checkKeys(f, "robot.ground_truth.forward", {"body", "joint"});
        if (f["body"]) s.forward_body = config::readString(f["body"], "robot.ground_truth.forward.body");
        if (f["joint"]) s.forward_entry = config::readString(f["joint"], "robot.ground_truth.forward.joint");
        if (s.forward_body.empty() == s.forward_entry.empty())
          config::fail("robot.ground_truth.forward", "give exactly one of body (its frame's x) or joint (a slide joint's position)");
      }
      if (g["forward_weight"]) s.forward_weight = config::readNumber(g["forward_weight"], "robot.ground_truth.forward_weight");
      if (g["ctrl_cost_weight"])
        s.ctrl_cost_weight = config::readNumber(g["ctrl_cost_weight"], "robot.ground_truth.ctrl_cost_weight", 0.0);
      if (g["healthy_reward"]) s.healthy_reward = config::readNumber(g["healthy_reward"], "robot.ground_truth.healthy_reward");
      if (const YAML::Node t = g["terms"]) {
        if (!t.IsSequence()) config::fail("robot.ground_truth.terms", "expected a list of {monomial, weight}");
        for (std::size_t i = 0; i < t.size(); ++i) {
          const std::string w = "robot.ground_truth.terms[" + std::to_string(i) + "]";
          config::checkKeys(t[i], w, {"monomial", "weight"});
          GroundTruthTerm term;
          term.monomial = config::readString(config::require(t[i], "monomial", w), w + ".monomial");
          term.weight = config::readNumber(config::require(t[i], "weight", w), w + ".weight");
          s.terms.push_back(term);
        }
      }
    }
    if (const YAML::Node b = r["bag"]) {
      config::checkKeys(b, "robot.bag", {"joint_states", "odometry", "base_pose", "base_frames", "ignore_joints"});
      if (b["joint_states"]) s.bag.joint_states = config::readString(b["joint_states"], "robot.bag.joint_states");
      if (b["odometry"]) s.bag.odometry = config::readString(b["odometry"], "robot.bag.odometry");
      if (const YAML::Node bp = b["base_pose"]) {  // a topic, or {topic, body}
        if (bp.IsMap()) {
          config::checkKeys(bp, "robot.bag.base_pose", {"topic", "body"});
          s.bag.base_pose = config::readString(config::require(bp, "topic", "robot.bag.base_pose"), "robot.bag.base_pose.topic");
          if (bp["body"]) s.bag.base_pose_body = config::readString(bp["body"], "robot.bag.base_pose.body");
        } else {
          s.bag.base_pose = config::readString(bp, "robot.bag.base_pose");
        }
      }
      if (const YAML::Node f = b["base_frames"]; f && !(f.IsMap() && f.size() == 0)) {
        config::checkKeys(f, "robot.bag.base_frames", {"parent", "child"});
        s.bag.base_parent = config::readString(config::require(f, "parent", "robot.bag.base_frames"), "robot.bag.base_frames.parent");
        s.bag.base_child = config::readString(config::require(f, "child", "robot.bag.base_frames"), "robot.bag.base_frames.child");
      }
      s.bag.ignore_joints = config::readStrings(b["ignore_joints"], "robot.bag.ignore_joints");
      if (int(!s.bag.odometry.empty()) + int(!s.bag.base_child.empty()) + int(!s.bag.base_pose.empty()) > 1)
        config::fail("robot.bag", "give one of odometry, base_pose and base_frames for the base");
    }
    return s;
  });
}

namespace {
std::mutex description_mu;
std::map<std::string, std::string>& descriptions() {
  static std::map<std::string, std::string> d;
  return d;
}
}  // namespace

void setRobotDescription(const std::string& name, const std::string& urdf_path) {
  std::lock_guard<std::mutex> lock(description_mu);
  descriptions()[name] = urdf_path;
}

std::string robotDescriptionPath(const std::string& name) {
  std::lock_guard<std::mutex> lock(description_mu);
  const auto& d = descriptions();
  if (auto it = d.find(name); it != d.end()) return it->second;
  if (auto it = d.find("*"); it != d.end()) return it->second;
  return "";
}

std::string prepareUrdf(const RobotSpec& spec, const std::string& text, int* visuals_dropped) {
  const std::string where = spec.model_path;
  auto bad = [&](const std::string& what) { throw std::invalid_argument(where + ": " + what); };
  if (text.find("<mujoco") != std::string::npos)
    bad("has a <mujoco> element of its own; treward sets MuJoCo's compiler options for a URDF (mesh paths, "
        "visuals, the base): remove it, and give the rest in the task file's robot.urdf section");
  // 0. Comments out (a comment may mention <mesh> or <visual>).
  std::string src;
  src.reserve(text.size());
  for (std::size_t i = 0;;) {
    const std::size_t at = text.find("<!--", i);
    if (at == std::string::npos) {
      src.append(text, i, std::string::npos);
      break;
    }
    src.append(text, i, at - i);
    const std::size_t end = text.find("-->", at + 4);
    if (end == std::string::npos) bad("a comment is not closed");
    i = end + 3;
  }
  // 1. <visual> elements out.
  const auto isElement = [](const std::string& t, std::size_t at, std::size_t len) {  // "<visual", not "<visualx"
    const char c = at + len < t.size() ? t[at + len] : '>';
    return c == '>' || c == '/' || std::isspace(static_cast<unsigned char>(c));
  };
  std::string out;
  out.reserve(src.size());
  int dropped = 0;
  for (std::size_t i = 0;;) {
    const std::size_t at = src.find("<visual", i);
    if (at == std::string::npos) {
      out.append(src, i, std::string::npos);
      break;
    }
    if (!isElement(src, at, 7)) {
      out.append(src, i, at + 7 - i);
      i = at + 7;
      continue;
    }
    out.append(src, i, at - i);
    const std::size_t gt = src.find('>', at);
    if (gt == std::string::npos) bad("a <visual> element is not closed");
    if (src[gt - 1] == '/') {
      i = gt + 1;
    } else {
      const std::size_t close = src.find("</visual>", gt);
      if (close == std::string::npos) bad("a <visual> element has no </visual>");
      i = close + 9;
    }
    ++dropped;
  }
  if (visuals_dropped) *visuals_dropped = dropped;
  // 2. Collision meshes: absolute paths of a format MuJoCo reads.
  const std::string dir = dirOf(spec.model_path);
  std::string res;
  res.reserve(out.size());
  for (std::size_t i = 0;;) {
    const std::size_t at = out.find("<mesh", i);
    if (at == std::string::npos) {
      res.append(out, i, std::string::npos);
      break;
    }
    const std::size_t gt = out.find('>', at);
    const std::size_t fa = out.find("filename", at);
    if (!isElement(out, at, 5) || gt == std::string::npos || fa == std::string::npos || fa > gt) {
      res.append(out, i, at + 5 - i);
      i = at + 5;
      continue;
    }
    std::size_t q = out.find_first_of("\"'", fa);
    if (q == std::string::npos || q > gt) bad("a <mesh> filename has no quoted value");
    const char quote = out[q];
    const std::size_t qe = out.find(quote, q + 1);
    const std::string file = out.substr(q + 1, qe - q - 1);
    std::string path;
    if (file.rfind("package://", 0) == 0) {
      try {
        path = resolvePackageUri(file);
      } catch (const std::invalid_argument& e) {
        bad(std::string("collision mesh ") + e.what());
      }
    } else if (file.rfind("file://", 0) == 0) {
      path = file.substr(7);
    } else {
      path = !file.empty() && file.front() == '/' ? file : dir + "/" + file;
    }
    const std::string ext = core::lower(path.substr(path.find_last_of('.') == std::string::npos ? path.size() : path.find_last_of('.')));
    if (ext != ".stl" && ext != ".obj" && ext != ".msh") {
      const std::string stl = path.substr(0, path.size() - ext.size()) + ".stl";
      bad("collision mesh '" + file + "' is " + (ext == ".dae" ? std::string("COLLADA (.dae)") : "'" + ext + "'") +
          ", which MuJoCo cannot read (it reads STL, OBJ and MSH): convert it, e.g. `assimp export " + path + " " + stl +
          "` (Debian's assimp-utils), and point the <collision> at the .stl, or give that link a box, cylinder or "
          "sphere collision");
    }
    if (!io::isRegularFile(path)) bad("collision mesh '" + file + "' not found (looked for " + path + ")");
    res.append(out, i, q + 1 - i);
    res += path;
    i = qe;
  }
  // 3. MuJoCo keeps the paths (and, for a planar base, the root link as a body of its own; the
  // fixed links of a robot are otherwise fused into their parents, their inertia summed).
  const std::size_t robot = res.find("<robot");
  const std::size_t gt = robot == std::string::npos ? robot : res.find('>', robot);
  if (gt == std::string::npos) bad("no <robot> element");
  // balanceinertia: a URDF's massless-looking sensor links often break the triangle inequality
  // of their inertia, which MuJoCo refuses; it changes nothing of a valid inertia.
  std::string added = std::string("\n  <mujoco><compiler strippath=\"false\" discardvisual=\"true\" balanceinertia=\"true\"") +
                      (spec.base == "planar" ? " fusestatic=\"false\"" : "") + "/></mujoco>";
  // 4. A floating base: a URDF floating joint (MuJoCo's free joint) from the world to the root
  // link, named after it, at base_height.
  if (spec.base == "floating") {
    const auto names = [&](const std::string& open) {  // values of open="..." (e.g. <link name=")
      std::vector<std::string> out;
      for (std::size_t i = res.find(open); i != std::string::npos; i = res.find(open, i + 1)) {
        const std::size_t a = i + open.size(), b = res.find('"', a);
        if (b != std::string::npos) out.push_back(res.substr(a, b - a));
      }
      return out;
    };
    const std::vector<std::string> links = names("<link name=\""), children = names("<child link=\"");
    std::vector<std::string> roots;
    for (const auto& l : links)
      if (std::find(children.begin(), children.end(), l) == children.end()) roots.push_back(l);
    if (roots.size() != 1)
      bad("robot.urdf.base floating needs one root link (a link that is no joint's child); found " +
          (roots.empty() ? std::string("none") : core::join(roots)));
    if (roots[0] == "world")
      bad("robot.urdf.base floating: the root link is 'world' already (the URDF states its base joints); "
          "leave robot.urdf.base fixed");
    added += "\n  <link name=\"world\"/>\n  <joint name=\"" + roots[0] + "\" type=\"floating\"><parent link=\"world\"/>"
             "<child link=\"" + roots[0] + "\"/><origin xyz=\"0 0 " + fmt(spec.base_height) + "\"/></joint>";
  }
  res.insert(gt + 1, added);
  return res;
}

std::string resolvePackageUri(const std::string& uri) {
  const std::string rest = uri.substr(std::string("package://").size());
  const auto slash = rest.find('/');
  const std::string pkg = rest.substr(0, slash);
  const std::string tail = slash == std::string::npos ? "" : rest.substr(slash);
  std::vector<std::string> roots;
  if (pkg == "treward") roots = io::packageDirs();
  if (const char* rpp = std::getenv("ROS_PACKAGE_PATH"); rpp && *rpp)
    for (const auto& d : split(rpp, ':'))
      if (!d.empty()) roots.push_back(d);
  for (const auto& root : roots) {
    const std::string dir = findPackageUnder(root, pkg, 4);
    if (!dir.empty()) return dir + tail;
  }
  throw std::invalid_argument("'" + uri + "': package '" + pkg + "' not found under ROS_PACKAGE_PATH (" +
                              (roots.empty() ? std::string("empty") : core::join(roots)) +
                              "); source the workspace's devel/setup.bash or give the model's path");
}

namespace {

// The robot of the task file @p path (as io::findTaskFile() gives it), from @p parsed when the
// caller has read it already (sim::resolveTask), else read here; kept per path for the process.
std::shared_ptr<const RobotSpec> robotOfFile(const std::string& path, const io::TaskFile* parsed) {
  static std::mutex mu;
  static std::map<std::string, std::shared_ptr<const RobotSpec>> cache;
  {
    std::lock_guard<std::mutex> lock(mu);
    if (auto it = cache.find(path); it != cache.end()) return it->second;
  }
  std::shared_ptr<const io::TaskFile> read;
  if (!parsed) {
    read = io::TaskFile::load(path);
    parsed = read.get();
  }
  if (!parsed->hasRobot())
    throw std::invalid_argument(path + ": no robot: section (a task file defines its robot there; "
                                "see config/task_template.yaml and docs/robots.md)");
  auto spec = std::make_shared<const RobotSpec>(RobotSpec::fromYaml(parsed->robot, path));
  std::lock_guard<std::mutex> lock(mu);
  return cache.emplace(path, spec).first->second;
}

}  // namespace

ResolvedTask resolveTask(const std::string& task, const std::string& config, RobotNeed need) {
  ResolvedTask r;
  r.name = task;
  r.settings = io::loadTaskFile(task, config);
  r.file = r.settings->path;
  if (!config.empty() && r.settings->hasRobot()) {
    const std::string path = io::absolutePath(config);
    r.name = path;
    // A shipped task file stands for its task name (runs of `task: hopper` stay comparable).
    for (const auto& name : io::shippedTaskNames()) {
      const std::string shipped = io::findPackageFile("config/tasks/" + name + ".yaml");
      char a[PATH_MAX], b[PATH_MAX];
      if (!shipped.empty() && ::realpath(shipped.c_str(), a) && ::realpath(path.c_str(), b) && std::string(a) == b)
        r.name = name;
    }
  }
  if (!r.name.empty() && (need == RobotNeed::Required || hasTaskFile(r.name))) {
    const std::string robot_file = io::findTaskFile(r.name);
    // the settings' file is the robot's own file (a task name, or a config with robot:): read once
    const bool same = !r.file.empty() && io::absolutePath(r.file) == robot_file;
    r.robot = robotOfFile(robot_file, same ? r.settings.get() : nullptr);
  }
  return r;
}

bool hasTaskFile(const std::string& task) {
  return !task.empty() && (io::isFileSpec(task) || !io::taskFilePath(task).empty());
}

std::string taskDisplayName(const std::string& task) {
  if (!io::isFileSpec(task)) return task;
  try {
    return loadRobot(task)->name;
  } catch (const std::exception&) {
    return task;
  }
}

std::shared_ptr<const RobotSpec> loadRobot(const std::string& task) {
  return robotOfFile(io::findTaskFile(task), nullptr);
}

ModelPtr compileRobotModel(const RobotSpec& spec) {
  const bool additions = spec.urdf || !spec.actuators.empty();
  if (!additions) return loadModel(spec.model_path);
  auto fail = [&](const std::string& what) {
    throw std::runtime_error("treward::sim: robot '" + spec.name + "' (" + spec.task_file + "), model '" +
                             spec.model_path + "': " + what);
  };
  // Let MuJoCo compile the file once, then export it as MJCF and add what the task file declares.
  // mj_saveLastXML exports MuJoCo's global "last loaded" model: one load-and-export at a time.
  static std::mutex export_mu;
  std::unique_lock<std::mutex> export_lock(export_mu);
  std::array<char, 2048> err{};
  std::string load_path = spec.model_path;
  std::string prepared_path;  // the prepared URDF (removed below)
  if (spec.urdf) {
    int dropped = 0;
    const std::string prepared = prepareUrdf(spec, readText(spec.model_path), &dropped);
    static std::mutex said_mu;
    static std::map<std::string, bool> said;
    if (dropped > 0) {
      std::lock_guard<std::mutex> lock(said_mu);
      if (!said[spec.model_path])
        std::fprintf(stderr, "[treward] %s: %d <visual> element%s left out (physics uses the <collision> ones)\n",
                     spec.model_path.c_str(), dropped, dropped == 1 ? "" : "s");
      said[spec.model_path] = true;
    }
    char ut[] = "/tmp/treward_urdf_XXXXXX.urdf";
    const int ufd = ::mkstemps(ut, 5);
    if (ufd < 0) fail("cannot create a temporary file in /tmp");
    ::close(ufd);
    prepared_path = ut;
    std::ofstream(prepared_path) << prepared;
    load_path = prepared_path;
  }
  mjModel* raw = mj_loadXML(load_path.c_str(), nullptr, err.data(), static_cast<int>(err.size()));
  if (!prepared_path.empty()) ::unlink(prepared_path.c_str());
  if (!raw) fail(std::string("MuJoCo could not load it: ") + (err[0] ? err.data() : "unknown error"));
  ModelPtr first(raw, [](mjModel* m) { mj_deleteModel(m); });
  if (first->nu > 0 && !spec.actuators.empty())
    throw std::invalid_argument(spec.task_file + ": robot.urdf.actuators: the model '" + spec.model +
                                "' has actuators of its own (" + std::to_string(first->nu) + "); remove one of the two");
  for (std::size_t i = 0; i < spec.actuators.size(); ++i) {
    const int j = mj_name2id(first.get(), mjOBJ_JOINT, spec.actuators[i].joint.c_str());
    if (j < 0 || (first->jnt_type[j] != mjJNT_HINGE && first->jnt_type[j] != mjJNT_SLIDE)) {
      std::vector<std::string> joints;
      for (int k = 0; k < first->njnt; ++k)
        if (first->jnt_type[k] == mjJNT_HINGE || first->jnt_type[k] == mjJNT_SLIDE)
          joints.emplace_back(mj_id2name(first.get(), mjOBJ_JOINT, k) ? mj_id2name(first.get(), mjOBJ_JOINT, k) : "");
      throw std::invalid_argument(spec.task_file + ": robot.urdf.actuators[" + std::to_string(i) + "].joint: '" +
                                  spec.actuators[i].joint + "' is not a hinge or slide joint of '" + spec.model +
                                  "' (its joints: " + core::join(joints) + ")");
    }
  }
  char tmpl[] = "/tmp/treward_model_XXXXXX.xml";
  const int fd = ::mkstemps(tmpl, 4);
  if (fd < 0) fail("cannot create a temporary file in /tmp");
  ::close(fd);
  const std::string tmp = tmpl;
  std::array<char, 1024> serr{};
  if (!mj_saveLastXML(tmp.c_str(), first.get(), serr.data(), static_cast<int>(serr.size()))) {
    ::unlink(tmp.c_str());
    fail(std::string("MuJoCo could not export it as MJCF: ") + serr.data());
  }
  export_lock.unlock();
  std::string xml;
  {
    std::ifstream f(tmp);
    std::stringstream ss;
    ss << f.rdbuf();
    xml = ss.str();
  }
  auto insertAfterTag = [&](const std::string& tag, const std::string& text) {
    const auto at = xml.find(tag);
    if (at == std::string::npos) return false;
    const auto end = xml.find('>', at);
    xml.insert(end + 1, text);
    return true;
  };
  // Meshes are looked up beside the original file, not beside the temporary export.
  if (const auto c = xml.find("<compiler"); c != std::string::npos && xml.find("meshdir", c) > xml.find('>', c))
    xml.insert(c + 9, " meshdir=\"" + dirOf(spec.model_path) + "/\"");
  if (spec.urdf) {
    std::ostringstream opt;
    if (spec.timestep > 0) opt << "\n  <option timestep=\"" << fmt(spec.timestep) << "\"/>";
    if (!opt.str().empty() && !insertAfterTag("<compiler", opt.str())) fail("the MJCF export has no <compiler>");
    if (spec.joint_damping > 0 || spec.joint_armature > 0) {
      std::ostringstream d;
      d << "<default>\n    <joint";
      if (spec.joint_damping > 0) d << " damping=\"" << fmt(spec.joint_damping) << "\"";
      if (spec.joint_armature > 0) d << " armature=\"" << fmt(spec.joint_armature) << "\"";
      d << "/>\n  </default>";
      const auto at = xml.find("<default/>");
      if (at == std::string::npos) fail("the MJCF export has default classes already; cannot add joint defaults");
      xml.replace(at, 10, d.str());
    }
    if (spec.floor &&
        !insertAfterTag("<worldbody", "\n    <light directional=\"true\" pos=\"0 0 3\" dir=\"0 0 -1\"/>"
                                      "\n    <geom name=\"floor\" type=\"plane\" size=\"50 50 0.1\" condim=\"3\" "
                                      "rgba=\"0.8 0.9 0.8 1\"/>"))
      fail("the MJCF export has no <worldbody>");
    if (spec.base == "planar") {
      // The root link's body (the first body of the worldbody) gets the base joints.
      const auto wb = xml.find("<worldbody");
      const auto at = wb == std::string::npos ? wb : xml.find("<body", wb);
      if (at == std::string::npos) fail("the MJCF export has no body to give a " + spec.base + " base");
      const auto end = xml.find('>', at);
      std::string tag = xml.substr(at, end - at);  // "<body name=\"base\" pos=\"0 0 0\""
      const auto name_at = tag.find("name=\"");
      const std::string root =
          name_at == std::string::npos ? std::string("base") : tag.substr(name_at + 6, tag.find('"', name_at + 6) - name_at - 6);
      if (const auto pos = tag.find(" pos=\""); pos != std::string::npos)
        tag.erase(pos, tag.find('"', pos + 6) + 1 - pos);
      const bool self_closing = !tag.empty() && tag.back() == '/';
      if (self_closing) fail("the root link '" + root + "' has nothing to move (no inertia, no child)");
      tag += " pos=\"0 0 " + fmt(spec.base_height) + "\"";
      for (const char* j : {"rootx", "rootz", "rooty"})
        if (xml.find(std::string("joint name=\"") + j + "\"") != std::string::npos)
          fail(std::string("the URDF has a joint named '") + j + "' already; a planar base adds rootx, rootz, rooty");
      const std::string joints =
          "\n      <joint name=\"rootx\" type=\"slide\" axis=\"1 0 0\" limited=\"false\" damping=\"0\" armature=\"0\"/>"
          "\n      <joint name=\"rootz\" type=\"slide\" axis=\"0 0 1\" limited=\"false\" damping=\"0\" armature=\"0\"/>"
          "\n      <joint name=\"rooty\" type=\"hinge\" axis=\"0 1 0\" limited=\"false\" damping=\"0\" armature=\"0\"/>";
      xml.replace(at, end - at, tag);
      xml.insert(at + tag.size() + 1, joints);
    }
  }
  if (!spec.actuators.empty()) {
    std::ostringstream a;
    a << "  <actuator>\n";
    for (const auto& act : spec.actuators) {
      a << "    <" << (act.position ? "position" : "motor") << " name=\"" << act.joint << "\" joint=\"" << act.joint
        << "\" ctrllimited=\"true\" ctrlrange=\"" << fmt(act.ctrl_low) << " " << fmt(act.ctrl_high) << "\"";
      if (act.position) a << " kp=\"" << fmt(act.kp) << "\"";
      else a << " gear=\"" << fmt(act.gear) << "\"";
      a << "/>\n";
    }
    a << "  </actuator>\n";
    const auto end = xml.rfind("</mujoco>");
    if (end == std::string::npos) fail("the MJCF export has no </mujoco>");
    xml.insert(end, a.str());
  }
  {
    std::ofstream f(tmp, std::ios::trunc);
    f << xml;
  }
  try {
    ModelPtr model = loadModel(tmp);
    ::unlink(tmp.c_str());
    return model;
  } catch (const std::exception& e) {
    ::unlink(tmp.c_str());
    fail(std::string("after adding the task file's actuators/floor/options: ") + e.what());
  }
  return nullptr;
}

}  // namespace treward::sim
