// Every key of every configuration round-trips (written by the same tables that load it, read
// back to the same value), and the shipped files state exactly the built-in defaults.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "config/mission_config.h"
#include "config/sim_config.h"
#include "config/slam_config.h"
#include "support/files.h"

namespace manifold::config {
namespace {

namespace fs = std::filesystem;
const std::string kRoot = MANIFOLD_SOURCE_DIR;

// A valid value of the field's type, range and choices that differs from the current one, near
// it (so that relations between keys, e.g. a gate that shrinks, still hold).
void Perturb(const Field& f) {
  if (auto* b = std::get_if<bool*>(&f.target)) {
    **b = !**b;
  } else if (auto* s = std::get_if<std::string*>(&f.target)) {
    if (f.choices.empty()) {
      **s += "x";
    } else {
      for (const auto& c : f.choices) {
        if (c != **s) { **s = c; break; }
      }
    }
  } else if (auto* d = std::get_if<double*>(&f.target)) {
    const double v = **d;
    auto ok = [&](double x) { return x != v && x <= f.hi && (f.lo_open ? x > f.lo : x >= f.lo); };
    for (double x : {v * 1.1, v * 0.9, v + 0.25, v - 0.25, 0.5 * (f.lo + f.hi)}) {
      if (std::isfinite(x) && ok(x)) { **d = x; return; }
    }
  } else {
    const double lo = f.lo, hi = f.hi;
    auto set = [&](auto* p) {
      const auto v = *p;
      *p = static_cast<double>(v + 1) <= hi ? v + 1 : (static_cast<double>(v - 1) >= lo ? v - 1 : v);
    };
    if (auto* i = std::get_if<int*>(&f.target)) set(*i);
    if (auto* i = std::get_if<std::int64_t*>(&f.target)) set(*i);
  }
}

void PerturbAll(const Section& section, const std::vector<std::string>& skip = {}) {
  for (const Field& f : section.fields) {
    if (std::find(skip.begin(), skip.end(), f.key) == skip.end()) Perturb(f);
  }
  for (const auto& [name, child] : section.children) PerturbAll(child, skip);
}

// Lines of the written text that are the same in both (keys whose value did not change).
std::vector<std::string> SameLines(const std::string& a, const std::string& b) {
  std::vector<std::string> la, same;
  std::istringstream sa(a), sb(b);
  for (std::string l; std::getline(sa, l);) la.push_back(l);
  std::size_t i = 0;
  for (std::string l; std::getline(sb, l); ++i) {
    if (i < la.size() && la[i] == l && l.find(':') + 1 < l.size()) same.push_back(l);
  }
  return same;
}

TEST(RoundTrip, EverySlamKeyReadsBackTheValueWritten) {
  SlamConfig c = DefaultSlamConfig();
  std::string prior = "auto";  // the default (motion_prior_auto)
  PerturbAll(SlamConfigSection(c, prior));
  c.motion_prior_auto = prior == "auto";
  if (!c.motion_prior_auto) c.slam.motion_prior = *ParseMotionPrior(prior);
  const std::string written = WriteSlamConfig(c);
  EXPECT_TRUE(SameLines(written, WriteSlamConfig(DefaultSlamConfig())).empty())
      << "keys the test did not change: " << ::testing::PrintToString(
             SameLines(written, WriteSlamConfig(DefaultSlamConfig())));
  const fs::path file = testing::FreshTestDir("round_trip") / "slam.yaml";
  testing::WriteText(file, written);
  auto loaded = LoadSlamConfig(file.string());
  ASSERT_TRUE(loaded.ok()) << loaded.error().Message() << "\n" << written;
  EXPECT_EQ(WriteSlamConfig(*loaded), written);
}

TEST(RoundTrip, EverySimulatorKeyReadsBackTheValueWritten) {
  sim::SimOptions o;
  PerturbAll(SimOptionsSection(o));
  const std::string written = WriteSimConfig(o);
  EXPECT_TRUE(SameLines(written, WriteSimConfig(sim::SimOptions{})).empty())
      << ::testing::PrintToString(SameLines(written, WriteSimConfig(sim::SimOptions{})));
  const fs::path file = testing::FreshTestDir("round_trip") / "sim.yaml";
  testing::WriteText(file, written);
  auto loaded = LoadSimConfig(file.string());
  ASSERT_TRUE(loaded.ok()) << loaded.error().Message() << "\n" << written;
  EXPECT_EQ(WriteSimConfig(*loaded), written);
}

TEST(RoundTrip, EveryMissionKeyReadsBackTheValueWritten) {
  MissionConfig c = DefaultMissionConfig();
  int port = c.port;
  std::string slam_config;
  PerturbAll(MissionConfigSection(c, port, slam_config), {"slam_config"});
  c.port = static_cast<std::uint16_t>(port);
  const std::string written = WriteMissionConfig(c);
  EXPECT_TRUE(SameLines(written, WriteMissionConfig(DefaultMissionConfig())).empty())
      << ::testing::PrintToString(SameLines(written, WriteMissionConfig(DefaultMissionConfig())));
  const fs::path file = testing::FreshTestDir("round_trip") / "mission.yaml";
  testing::WriteText(file, written);
  auto loaded = LoadMissionConfig(file.string());
  ASSERT_TRUE(loaded.ok()) << loaded.error().Message() << "\n" << written;
  EXPECT_EQ(WriteMissionConfig(*loaded), written);
}

// The shipped files are the built-in defaults written out (with comments): every key agrees.
TEST(ShippedFiles, SlamYamlStatesTheBuiltInDefaults) {
  auto c = LoadSlamConfig(kRoot + "/config/slam.yaml");
  ASSERT_TRUE(c.ok()) << c.error().Message();
  EXPECT_EQ(WriteSlamConfig(*c), WriteSlamConfig(DefaultSlamConfig()));
}

TEST(ShippedFiles, SlamLiveYamlStatesTheMissionDefaults) {
  auto c = LoadSlamConfig(kRoot + "/config/missions/slam-live.yaml");
  ASSERT_TRUE(c.ok()) << c.error().Message();
  EXPECT_EQ(WriteSlamConfig(*c), WriteSlamConfig(DefaultMissionSlamConfig()));
}

TEST(ShippedFiles, SimYamlStatesTheBuiltInDefaults) {
  auto o = LoadSimConfig(kRoot + "/config/sim.yaml");
  ASSERT_TRUE(o.ok()) << o.error().Message();
  EXPECT_EQ(WriteSimConfig(*o), WriteSimConfig(sim::SimOptions{}));
}

}  // namespace
}  // namespace manifold::config
