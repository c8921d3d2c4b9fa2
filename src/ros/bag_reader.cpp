#include "treward/ros/bag_reader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>

#include <nav_msgs/Odometry.h>
#include <ros/exception.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Float64MultiArray.h>
#include <treward/EpisodeReturn.h>
#include <treward/State.h>

#include "treward/core/episodes.h"
#include "treward/core/strings.h"

namespace treward::rosio {
namespace {

using core::lower;

std::string joinNames(const std::vector<std::string>& v) { return "[" + core::join(v) + "]"; }

std::vector<BagTopic> topicsOf(const rosbag::Bag& bag) {
  std::map<std::string, BagTopic> by_name;
  rosbag::View all(bag);
  for (const rosbag::ConnectionInfo* c : all.getConnections()) {
    BagTopic& t = by_name[c->topic];
    t.topic = c->topic;
    if (t.datatype.empty())
      t.datatype = c->datatype;
    else if (t.datatype != c->datatype && t.datatype.find(c->datatype) == std::string::npos)
      t.datatype += "|" + c->datatype;  // recorded from publishers of different types
  }
  for (auto& kv : by_name) {
    rosbag::View v(bag, rosbag::TopicQuery(kv.first));
    kv.second.messages = v.size();
  }
  std::vector<BagTopic> out;
  for (auto& kv : by_name) out.push_back(kv.second);
  return out;
}

/// The two times of a message of the state topic (the stamp source is chosen once all are read).
struct Stamps {
  double header_t = 0.0, receipt_t = 0.0;
  bool header_zero = true;
};

/// Resolves configured joint names against each JointState message.
class JointMapper {
 public:
  JointMapper(std::vector<std::string> joints, bool velocities)
      : joints_(std::move(joints)), velocities_(velocities) {}

  /// Append positions (and velocities) of the configured joints of @p m to @p out.
  void append(const sensor_msgs::JointState& m, std::size_t msg_index, std::vector<double>& out) {
    const std::string where = "JointState message " + std::to_string(msg_index);
    if (m.name.empty())
      throw std::runtime_error(where +
                               " has no joint names (name is empty); joints are looked "
                               "up by name");
    if (m.position.size() != m.name.size())
      throw std::runtime_error(where + " has " + std::to_string(m.position.size()) +
                               " positions for " + std::to_string(m.name.size()) + " names");
    if (velocities_ && m.velocity.size() != m.name.size())
      throw std::runtime_error(where + " has " + std::to_string(m.velocity.size()) +
                               " velocities for " + std::to_string(m.name.size()) +
                               " names (set joint_velocities false / --no-velocities to use "
                               "positions only)");
    if (joints_.empty()) joints_ = m.name;  // first message defines the order
    if (m.name != last_names_) {
      last_names_ = m.name;
      map_.assign(joints_.size(), 0);
      for (std::size_t j = 0; j < joints_.size(); ++j) {
        const auto it = std::find(m.name.begin(), m.name.end(), joints_[j]);
        if (it == m.name.end())
          throw std::runtime_error(where + " has no joint '" + joints_[j] + "' (it has " +
                                   joinNames(m.name) + ")");
        map_[j] = static_cast<std::size_t>(it - m.name.begin());
      }
    }
    for (std::size_t j : map_) out.push_back(m.position[j]);
    if (velocities_)
      for (std::size_t j : map_) out.push_back(m.velocity[j]);
  }

  std::vector<std::string> names() const {
    std::vector<std::string> n = joints_;
    if (velocities_)
      for (const auto& j : joints_) n.push_back(j + "_vel");
    return n;
  }

 private:
  std::vector<std::string> joints_;
  bool velocities_;
  std::vector<std::string> last_names_;
  std::vector<std::size_t> map_;
};

double odomValue(const nav_msgs::Odometry& m, const OdometryField& f) {
  switch (f.group) {
    case OdometryField::Position: {
      const auto& p = m.pose.pose.position;
      return f.component == 0 ? p.x : f.component == 1 ? p.y : p.z;
    }
    case OdometryField::Orientation: {
      const auto& q = m.pose.pose.orientation;
      return f.component == 0 ? q.x : f.component == 1 ? q.y : f.component == 2 ? q.z : q.w;
    }
    case OdometryField::Linear: {
      const auto& v = m.twist.twist.linear;
      return f.component == 0 ? v.x : f.component == 1 ? v.y : v.z;
    }
    case OdometryField::Angular: {
      const auto& v = m.twist.twist.angular;
      return f.component == 0 ? v.x : f.component == 1 ? v.y : v.z;
    }
  }
  return 0.0;
}

}  // namespace

namespace {
// true when @p path starts like a rosbag (its version line): a bag that then cannot be opened
// lacks its index, as a recorder that did not close it leaves it (NAME.bag.active).
bool hasBagHeader(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  char head[13] = {};
  f.read(head, sizeof head);
  return f.gcount() == static_cast<std::streamsize>(sizeof head) && std::string(head, sizeof head) == "#ROSBAG V2.0\n";
}
}  // namespace

void openBag(rosbag::Bag& bag, const std::string& path) {
  try {
    bag.open(path, rosbag::bagmode::Read);
  } catch (const rosbag::BagException& e) {
    std::string msg = path + ": cannot open as a rosbag: " + e.what();
    const bool active = path.size() > 7 && path.compare(path.size() - 7, 7, ".active") == 0;
    if (active || hasBagHeader(path))
      msg += ". It looks like a bag whose recorder did not close it (a killed or crashed `rosbag record` "
             "leaves NAME.bag.active without its index): run `rosbag reindex " + path +
             "` (it keeps the original as a .orig file) and read the reindexed bag";
    throw std::runtime_error(msg);
  }
}

namespace {
const core::EnumNames<InputType> kInputTypeNames{"input type",
                                                 {{"auto", InputType::Auto},
                                                  {"state", InputType::State},
                                                  {"float64_multi_array", InputType::Float64MultiArray},
                                                  {"joint_state", InputType::JointState},
                                                  {"odometry", InputType::Odometry},
                                                  {"", InputType::Auto},
                                                  {"treward/state", InputType::State},
                                                  {"float64multiarray", InputType::Float64MultiArray},
                                                  {"std_msgs/float64multiarray", InputType::Float64MultiArray},
                                                  {"jointstate", InputType::JointState},
                                                  {"sensor_msgs/jointstate", InputType::JointState},
                                                  {"nav_msgs/odometry", InputType::Odometry}}};
const core::EnumNames<StampSource> kStampSourceNames{
    "stamp source",
    {{"auto", StampSource::Auto}, {"header", StampSource::Header}, {"receipt", StampSource::Receipt},
     {"", StampSource::Auto}}};
}  // namespace

InputType parseInputType(const std::string& name) { return kInputTypeNames.parse(name); }

std::string toString(InputType type) { return kInputTypeNames.name(type); }

std::string rosDataType(InputType type) {
  switch (type) {
    case InputType::Auto:
      return "";
    case InputType::State:
      return "treward/State";
    case InputType::Float64MultiArray:
      return "std_msgs/Float64MultiArray";
    case InputType::JointState:
      return "sensor_msgs/JointState";
    case InputType::Odometry:
      return "nav_msgs/Odometry";
  }
  return "";
}

StampSource parseStampSource(const std::string& name) { return kStampSourceNames.parse(name); }

std::string toString(StampSource source) { return kStampSourceNames.name(source); }

std::vector<BagTopic> listTopics(const std::string& bag_path) {
  rosbag::Bag bag;
  openBag(bag, bag_path);
  return topicsOf(bag);
}

std::string describeTopics(const std::vector<BagTopic>& topics) {
  if (topics.empty()) return "  (none: the bag is empty)";
  std::string out;
  for (std::size_t i = 0; i < topics.size(); ++i) {
    out += (i ? "\n  " : "  ") + topics[i].topic + " (" + topics[i].datatype + ", " +
           std::to_string(topics[i].messages) + " messages)";
  }
  return out;
}

std::vector<OdometryField> parseOdometryField(const std::string& spec) {
  const auto bad = [&](const std::string& why) {
    return std::invalid_argument(
        "odometry field '" + spec + "': " + why +
        " (accepted: position[.x|.y|.z], orientation[.x|.y|.z|.w], linear[.x|.y|.z], "
        "angular[.x|.y|.z], optionally prefixed by pose. / pose.pose. / twist. / twist.twist.)");
  };
  std::string s = lower(spec);
  int prefix = 0;  // 1 = pose, 2 = twist
  for (const char* p : {"pose.pose.", "pose."})
    if (s.rfind(p, 0) == 0) {
      s = s.substr(std::string(p).size());
      prefix = 1;
      break;
    }
  if (prefix == 0)
    for (const char* p : {"twist.twist.", "twist."})
      if (s.rfind(p, 0) == 0) {
        s = s.substr(std::string(p).size());
        prefix = 2;
        break;
      }
  std::string group = s, comp;
  const auto dot = s.find('.');
  if (dot != std::string::npos) {
    group = s.substr(0, dot);
    comp = s.substr(dot + 1);
  }
  OdometryField::Group g;
  int ncomp = 3;
  if (group == "position") {
    g = OdometryField::Position;
  } else if (group == "orientation") {
    g = OdometryField::Orientation;
    ncomp = 4;
  } else if (group == "linear") {
    g = OdometryField::Linear;
  } else if (group == "angular") {
    g = OdometryField::Angular;
  } else {
    throw bad("unknown field");
  }
  const bool is_pose = g == OdometryField::Position || g == OdometryField::Orientation;
  if ((prefix == 1 && !is_pose) || (prefix == 2 && is_pose)) throw bad("wrong prefix");
  static const char* kComp = "xyzw";
  std::vector<OdometryField> out;
  if (comp.empty()) {
    for (int c = 0; c < ncomp; ++c) out.push_back({g, c, group + "." + std::string(1, kComp[c])});
    return out;
  }
  if (comp.size() != 1) throw bad("unknown component '" + comp + "'");
  const auto pos = std::string(kComp, static_cast<std::size_t>(ncomp)).find(comp[0]);
  if (pos == std::string::npos) throw bad("unknown component '" + comp + "'");
  out.push_back({g, static_cast<int>(pos), group + "." + comp});
  return out;
}

std::vector<std::string> defaultOdometryFields() {
  return {"position", "orientation", "linear", "angular"};
}

TrajectorySet readTrajectories(const std::string& bag_path, const BagReadOptions& options) {
  if (options.topic.empty()) throw std::invalid_argument("bag reader: no state topic given");
  if (!std::isfinite(options.time_gap))
    throw std::invalid_argument("bag reader: time_gap must be a finite number of seconds");
  if (!options.episode_topic.empty() && options.episode_topic == options.topic)
    throw std::invalid_argument("bag reader: episode_topic equals the state topic " +
                                options.topic);
  // Odometry fields are checked before the bag is touched.
  std::vector<OdometryField> odom;
  std::vector<std::string> odom_names;
  for (const auto& spec :
       options.odom_fields.empty() ? defaultOdometryFields() : options.odom_fields)
    for (const auto& f : parseOdometryField(spec)) {
      if (std::find(odom_names.begin(), odom_names.end(), f.name) != odom_names.end())
        throw std::invalid_argument("odometry field '" + f.name + "' is configured twice");
      odom.push_back(f);
      odom_names.push_back(f.name);
    }
  for (std::size_t i = 0; i < options.joints.size(); ++i) {
    if (options.joints[i].empty())
      throw std::invalid_argument("bag reader: joints[" + std::to_string(i) + "] is empty");
    for (std::size_t j = 0; j < i; ++j)
      if (options.joints[j] == options.joints[i])
        throw std::invalid_argument("bag reader: joint '" + options.joints[i] +
                                    "' is listed twice");
  }

  rosbag::Bag bag;
  openBag(bag, bag_path);
  const std::string where = bag_path + ": topic " + options.topic;
  const std::vector<BagTopic> topics = topicsOf(bag);
  if (topics.empty()) throw std::runtime_error(bag_path + ": the bag is empty (no messages)");
  const auto it = std::find_if(topics.begin(), topics.end(),
                               [&](const BagTopic& t) { return t.topic == options.topic; });
  if (it == topics.end())
    throw std::runtime_error(bag_path + ": no topic " + options.topic +
                             " in the bag; its topics:\n" + describeTopics(topics));
  if (it->messages == 0) throw std::runtime_error(where + " has no messages");
  if (!options.episode_topic.empty() &&
      std::none_of(topics.begin(), topics.end(),
                   [&](const BagTopic& t) { return t.topic == options.episode_topic; }))
    throw std::runtime_error(bag_path + ": no episode topic " + options.episode_topic +
                             " in the bag; its topics:\n" + describeTopics(topics));

  TrajectorySet out;
  out.topic = options.topic;
  out.datatype = it->datatype;
  InputType type = options.type;
  if (type == InputType::Auto) {
    for (InputType t : {InputType::State, InputType::Float64MultiArray, InputType::JointState,
                        InputType::Odometry})
      if (rosDataType(t) == it->datatype) type = t;
    if (type == InputType::Auto)
      throw std::runtime_error(
          where + " has type " + it->datatype +
          ", which cannot be read as states (supported: treward/State, "
          "std_msgs/Float64MultiArray, sensor_msgs/JointState, nav_msgs/Odometry)");
  } else if (rosDataType(type) != it->datatype) {
    throw std::runtime_error(where + " has type " + it->datatype + ", not " + rosDataType(type) +
                             " as configured (type " + toString(type) + ")");
  }
  out.type = type;
  if (type == InputType::Float64MultiArray && options.stamp_source == StampSource::Header)
    throw std::invalid_argument(
        "bag reader: stamp_source header, but std_msgs/Float64MultiArray "
        "has no header");

  // Pass 1: every message of the topic (and the episode markers), in bag time order.
  core::StateSamples decoded;
  std::vector<core::StateSample>& samples = decoded.samples;
  std::vector<double>& values = decoded.values;
  std::vector<Stamps> stamps;
  samples.reserve(it->messages);
  stamps.reserve(it->messages);
  JointMapper joints(options.joints, options.joint_velocities);
  std::vector<std::string> topic_list{options.topic};
  if (!options.episode_topic.empty()) topic_list.push_back(options.episode_topic);
  rosbag::View view(bag, rosbag::TopicQuery(topic_list));
  bool marker = false;
  std::size_t index = 0;
  for (const rosbag::MessageInstance& mi : view) {
    if (mi.getTopic() == options.episode_topic) {
      marker = true;
      continue;
    }
    core::StateSample s;
    Stamps st;
    s.offset = values.size();
    st.receipt_t = mi.getTime().toSec();
    s.marker_before = marker;
    marker = false;
    const auto wrongType = [&]() {
      const std::string why =
          mi.getDataType() == rosDataType(type)
              ? "its definition differs from this build's (md5 " + mi.getMD5Sum() + ")"
              : "it is " + mi.getDataType();
      return std::runtime_error(where + ": message " + std::to_string(index) +
                                " cannot be read as " + rosDataType(type) + " (" + why + ")");
    };
    const auto setHeader = [&](const std_msgs::Header& h) {
      st.header_t = h.stamp.toSec();
      st.header_zero = h.stamp.isZero();
    };
    try {
      switch (type) {
        case InputType::State: {
          const auto m = mi.instantiate<treward::State>();
          if (!m) throw wrongType();
          setHeader(m->header);
          s.episode = m->episode;
          s.step = m->step;
          values.insert(values.end(), m->data.begin(), m->data.end());
          break;
        }
        case InputType::Float64MultiArray: {
          const auto m = mi.instantiate<std_msgs::Float64MultiArray>();
          if (!m) throw wrongType();
          const std::size_t off = std::min<std::size_t>(m->layout.data_offset, m->data.size());
          values.insert(values.end(), m->data.begin() + static_cast<std::ptrdiff_t>(off),
                        m->data.end());
          break;
        }
        case InputType::JointState: {
          const auto m = mi.instantiate<sensor_msgs::JointState>();
          if (!m) throw wrongType();
          setHeader(m->header);
          joints.append(*m, index, values);
          break;
        }
        case InputType::Odometry: {
          const auto m = mi.instantiate<nav_msgs::Odometry>();
          if (!m) throw wrongType();
          setHeader(m->header);
          for (const auto& f : odom) values.push_back(odomValue(*m, f));
          break;
        }
        case InputType::Auto:
          break;
      }
    } catch (const rosbag::BagException& e) {
      throw std::runtime_error(where + ": message " + std::to_string(index) + ": " + e.what());
    } catch (const ros::Exception& e) {
      throw std::runtime_error(where + ": message " + std::to_string(index) +
                               " cannot be decoded: " + e.what());
    } catch (const std::runtime_error& e) {
      const std::string msg = e.what();
      if (msg.rfind(bag_path, 0) == 0) throw;
      throw std::runtime_error(where + ": " + msg);
    }
    s.size = values.size() - s.offset;
    samples.push_back(s);
    stamps.push_back(st);
    ++index;
  }
  if (samples.empty()) throw std::runtime_error(where + " has no messages");
  if (type == InputType::JointState) out.state_names = joints.names();
  if (type == InputType::Odometry) out.state_names = odom_names;

  // Time source.
  StampSource src = options.stamp_source;
  if (type == InputType::Float64MultiArray) {
    src = StampSource::Receipt;
  } else if (src == StampSource::Auto) {
    const bool all_stamped = std::none_of(stamps.begin(), stamps.end(), [](const Stamps& t) { return t.header_zero; });
    src = all_stamped ? StampSource::Header : StampSource::Receipt;
  }
  out.stamp_source = src;
  for (std::size_t i = 0; i < samples.size(); ++i)
    samples[i].time = src == StampSource::Header ? stamps[i].header_t : stamps[i].receipt_t;

  // Pass 2: split, check and copy (core::splitTrajectories).
  core::SplitOptions split;
  split.rule.episode_field = type == InputType::State;
  split.rule.time_gap = options.time_gap;
  split.max_trajectories = options.max_trajectories;
  split.min_trajectories = options.min_trajectories;
  split.where = where;
  if (!options.episode_topic.empty()) split.marker_source = "messages on " + options.episode_topic;
  split.state_names = out.state_names;
  core::SplitTrajectories t = core::splitTrajectories(decoded, split);
  out.trajectories = std::move(t.trajectories);
  out.episode_ids = std::move(t.episode_ids);
  out.start_times = std::move(t.start_times);
  out.messages_read = t.samples_used;
  return out;
}

std::vector<EpisodeReturnRecord> readEpisodeReturns(const std::string& bag_path,
                                                    const std::string& topic) {
  rosbag::Bag bag;
  openBag(bag, bag_path);
  std::vector<EpisodeReturnRecord> out;
  rosbag::View view(bag, rosbag::TopicQuery(topic));
  for (const rosbag::MessageInstance& mi : view) {
    const auto m = mi.instantiate<treward::EpisodeReturn>();
    if (!m)
      throw std::runtime_error(bag_path + ": topic " + topic + " has type " + mi.getDataType() +
                               ", not treward/EpisodeReturn");
    EpisodeReturnRecord r;
    r.episode = m->episode;
    r.steps = m->steps;
    r.ground_truth_return = m->ground_truth_return;
    r.terminated = m->terminated;
    r.stamp = m->header.stamp.toSec();
    out.push_back(r);
  }
  return out;
}

}  // namespace treward::rosio
