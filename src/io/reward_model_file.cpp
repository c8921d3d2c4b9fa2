#include "treward/io/reward_model_file.h"

#include <stdexcept>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "treward/io/config.h"
#include "treward/io/files.h"

namespace treward::io {

// The math this layer reads and writes.
using namespace core;


std::string rewardModelToYaml(const core::RewardModel& m) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::Comment("treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j,"
                       " z = (clip(s, low, high) - offset) / scale");
  out << YAML::BeginMap;
  out << YAML::Key << "task" << YAML::Value << m.task();
  out << YAML::Key << "revision" << YAML::Value << m.revision();
  out << YAML::Key << "expression" << YAML::Value << m.expression(4);
  out << YAML::Key << "state_names" << YAML::Value << YAML::Flow << m.stateNames();
  out << YAML::Key << "normalizer" << YAML::Value << YAML::BeginMap;
  const auto vec = [](const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); };
  out << YAML::Key << "offset" << YAML::Value << YAML::Flow << vec(m.normalizer().offset());
  out << YAML::Key << "scale" << YAML::Value << YAML::Flow << vec(m.normalizer().scale());
  if (m.normalizer().clipped()) {  // bounded features: s is clipped to [low, high] first
    out << YAML::Key << "low" << YAML::Value << YAML::Flow << vec(m.normalizer().low());
    out << YAML::Key << "high" << YAML::Value << YAML::Flow << vec(m.normalizer().high());
  }
  out << YAML::EndMap;
  out << YAML::Key << "terms" << YAML::Value << YAML::BeginSeq;
  for (int k = 0; k < m.numTerms(); ++k) {
    const Monomial& mono = m.monomials()[k];
    out << YAML::BeginMap;
    out << YAML::Key << "expr" << YAML::Value << m.termExpr(k);
    out << YAML::Key << "weight" << YAML::Value << m.weights()[k];
    out << YAML::Key << "index" << YAML::Value << YAML::Flow
        << std::vector<int>(mono.index.begin(), mono.index.end());
    out << YAML::Key << "power" << YAML::Value << YAML::Flow
        << std::vector<int>(mono.power.begin(), mono.power.end());
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

void saveRewardModelYaml(const RewardModel& model, const std::string& path) {
  writeFileAtomic(path, rewardModelToYaml(model));
}

namespace {

struct YamlError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw YamlError(where + ": " + what);
}

// The configuration layer's readers; their errors become this file's YamlError.
template <class F>
auto checked(F read) -> decltype(read()) {
  try {
    return read();
  } catch (const std::invalid_argument& e) {
    throw YamlError(e.what());
  }
}
double finiteNumber(const YAML::Node& n, const std::string& where) {
  return checked([&] { return config::readNumber(n, where); });
}
long integer(const YAML::Node& n, const std::string& where) {
  return checked([&] { return config::readInteger(n, where); });
}
std::string scalarText(const YAML::Node& n, const std::string& where) {
  return checked([&] { return config::readString(n, where); });
}
std::vector<double> numberList(const YAML::Node& n, const std::string& where) {
  if (!n) fail(where, "missing");
  if (!n.IsSequence()) fail(where, "expected a list of numbers");
  return checked([&] { return config::readNumbers(n, where); });
}

}  // namespace

RewardModel rewardModelFromYaml(const std::string& text, const std::string& source) {
  YAML::Node root;
  try {
    root = config::parseText(text, source);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(std::string(e.what()) + " (not valid YAML)");
  }
  try {
    if (!root.IsMap()) fail(source, "top level must be a mapping with task, state_names, normalizer, terms");
    if (root["task"] && !root["task"].IsScalar() && !root["task"].IsNull())
      fail(source + ": task", "expected text");
    const std::string task = root["task"] && root["task"].IsScalar() ? root["task"].Scalar() : std::string();
    const YAML::Node norm = root["normalizer"];
    if (!norm || !norm.IsMap()) fail(source + ": normalizer", "missing (needs offset and scale lists)");
    const std::vector<double> off = numberList(norm["offset"], source + ": normalizer.offset");
    const std::vector<double> sc = numberList(norm["scale"], source + ": normalizer.scale");
    if (off.empty()) fail(source + ": normalizer.offset", "must not be empty");
    if (sc.size() != off.size())
      fail(source + ": normalizer.scale", "has " + std::to_string(sc.size()) +
                                              " values but offset has " + std::to_string(off.size()));
    for (std::size_t i = 0; i < sc.size(); ++i)
      if (sc[i] <= 0) fail(source + ": normalizer.scale[" + std::to_string(i) + "]", "must be > 0");
    const int d = static_cast<int>(off.size());
    std::vector<double> lo, hi;  // optional clip bounds (bounded features)
    if (norm["low"] || norm["high"]) {
      if (!norm["low"] || !norm["high"])
        fail(source + ": normalizer", std::string("has ") + (norm["low"] ? "low" : "high") +
                                          " but not " + (norm["low"] ? "high" : "low") + " (give both or neither)");
      lo = numberList(norm["low"], source + ": normalizer.low");
      hi = numberList(norm["high"], source + ": normalizer.high");
      if (static_cast<int>(lo.size()) != d)
        fail(source + ": normalizer.low", "has " + std::to_string(lo.size()) + " values but offset has " +
                                              std::to_string(d));
      if (static_cast<int>(hi.size()) != d)
        fail(source + ": normalizer.high", "has " + std::to_string(hi.size()) + " values but offset has " +
                                               std::to_string(d));
      for (int i = 0; i < d; ++i)
        if (!(lo[static_cast<std::size_t>(i)] < hi[static_cast<std::size_t>(i)]))
          fail(source + ": normalizer.low[" + std::to_string(i) + "]", "must be < high[" + std::to_string(i) + "]");
    }
    std::vector<std::string> names;
    if (root["state_names"]) {
      const YAML::Node sn = root["state_names"];
      if (!sn.IsSequence()) fail(source + ": state_names", "expected a list of names");
      if (static_cast<int>(sn.size()) != d)
        fail(source + ": state_names", "has " + std::to_string(sn.size()) + " names but the normalizer has " +
                                           std::to_string(d) + " dimensions");
      for (std::size_t i = 0; i < sn.size(); ++i) {
        if (!sn[i].IsScalar() || sn[i].Scalar().empty())
          fail(source + ": state_names[" + std::to_string(i) + "]", "expected a non-empty name");
        names.push_back(sn[i].Scalar());
      }
    } else {
      names = defaultStateNames(d);
    }
    const YAML::Node terms = root["terms"];
    if (!terms) fail(source + ": terms", "missing");
    if (!terms.IsSequence()) fail(source + ": terms", "expected a list of terms");
    std::vector<Monomial> monos;
    std::vector<std::string> exprs;  // checked against index/power by validateRewardModelParts()
    Eigen::VectorXd w(static_cast<Eigen::Index>(terms.size()));
    for (std::size_t k = 0; k < terms.size(); ++k) {
      const std::string where = source + ": terms[" + std::to_string(k) + "]";
      const YAML::Node t = terms[k];
      if (!t.IsMap()) fail(where, "expected a mapping with weight and index/power (or expr)");
      if (!t["weight"]) fail(where + ".weight", "missing");
      w[static_cast<Eigen::Index>(k)] = finiteNumber(t["weight"], where + ".weight");
      Monomial m;
      std::string expr;
      if (t["index"] || t["power"]) {
        if (!t["index"] || !t["index"].IsSequence()) fail(where + ".index", "missing or not a list");
        if (!t["power"] || !t["power"].IsSequence()) fail(where + ".power", "missing or not a list");
        if (t["index"].size() != t["power"].size())
          fail(where, "index has " + std::to_string(t["index"].size()) + " entries but power has " +
                          std::to_string(t["power"].size()));
        if (t["index"].size() == 0) fail(where + ".index", "must not be empty");
        for (std::size_t j = 0; j < t["index"].size(); ++j) {
          const std::string wi = where + ".index[" + std::to_string(j) + "]";
          const std::string wp = where + ".power[" + std::to_string(j) + "]";
          const long i = integer(t["index"][j], wi);
          const long p = integer(t["power"][j], wp);
          // Only what the uint16 fields can hold; the ranges are validateRewardModelParts()'s.
          if (i < 0 || i > 65535)
            fail(wi, std::to_string(i) + " is out of range for " + std::to_string(d) + " state dimensions");
          if (p < 0 || p > 65535)
            fail(wp, std::to_string(p) + " is out of range 1.." + std::to_string(kMaxMonomialPower));
          m.index.push_back(static_cast<uint16_t>(i));
          m.power.push_back(static_cast<uint16_t>(p));
        }
        if (t["expr"]) expr = scalarText(t["expr"], where + ".expr");
      } else if (t["expr"]) {
        try {
          m = parseMonomial(scalarText(t["expr"], where + ".expr"), names);
        } catch (const std::invalid_argument& e) {
          fail(where + ".expr", e.what());
        }
      } else {
        fail(where, "needs index and power (or expr)");
      }
      monos.push_back(m);
      exprs.push_back(expr);
    }
    RewardModel model;
    try {
      const auto as_vec = [](const std::vector<double>& v) {
        return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())));
      };
      model = RewardModel(task, names, Normalizer(as_vec(off), as_vec(sc), as_vec(lo), as_vec(hi)), monos, w,
                          exprs);
    } catch (const ModelPartError& e) {  // point at the place in the file
      std::string at = e.field();
      if (e.term() >= 0) at = "terms[" + std::to_string(e.term()) + "]" + (at.empty() ? "" : "." + at);
      fail(at.empty() ? source : source + ": " + at, e.what());
    } catch (const std::invalid_argument& e) {
      fail(source, e.what());
    }
    if (root["revision"]) {
      const long r = integer(root["revision"], source + ": revision");
      if (r < 0 || r > static_cast<long>(std::numeric_limits<uint32_t>::max()))
        fail(source + ": revision", std::to_string(r) + " is out of range 0.." +
                                        std::to_string(std::numeric_limits<uint32_t>::max()));
      model.setRevision(static_cast<uint32_t>(r));
    }
    return model;
  } catch (const YamlError& e) {
    throw std::runtime_error(e.what());
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(source + ": " + e.what());
  }
}

RewardModel loadRewardModelYaml(const std::string& path) {
  return rewardModelFromYaml(readFile(path), path);
}

}  // namespace treward::io
