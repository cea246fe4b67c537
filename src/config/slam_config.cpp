#include "config/slam_config.h"

#include <yaml-cpp/yaml.h>

#include "config/yaml_fields.h"

namespace manifold::config {

namespace {

constexpr double kPi = 3.14159265358979323846;

Section SlamSection(slam::SlamOptions& s, std::string& prior) {
  auto& m = s.matcher;
  Section matcher{{{"max_iterations", &m.max_iterations, 1, 1000},
                   {"initial_gate_m", &m.initial_gate_m, 0.0, 10.0, true},
                   {"final_gate_m", &m.final_gate_m, 0.0, 10.0, true},
                   {"gate_shrink", &m.gate_shrink, 0.0, 1.0, true},
                   {"max_window_beams", &m.max_window_beams, 1, 1000},
                   {"min_correspondences", &m.min_correspondences, 3, 100000},
                   {"min_overlap_ratio", &m.min_overlap_ratio, 0.0, 1.0},
                   {"max_correction_m", &m.max_correction_m, 0.0, 100.0, true},
                   {"max_correction_rad", &m.max_correction_rad, 0.0, kPi, true},
                   {"degenerate_eigen_ratio", &m.degenerate_eigen_ratio, 0.0, 1.0},
                   {"min_degenerate_sigma_m", &m.min_degenerate_sigma_m, 0.0, 100.0},
                   {"max_degenerate_sigma_m", &m.max_degenerate_sigma_m, 0.0, 100.0},
                   {"range_sigma_m", &m.model.range_sigma_m, 0.0, 1.0, true},
                   {"max_usable_range_m", &m.model.filter.max_usable_range_m, 0.0, 1000.0},
                   {"min_range_m", &m.model.filter.min_range_m, 0.0, 100.0},
                   {"drop_blobs_narrower_than_m", &m.model.drop_blobs_narrower_than_m, 0.0, 10.0},
                   {"blob_jump_m", &m.model.blob_jump_m, 0.0, 10.0, true},
                   {"point_to_point_without_normal", &m.point_to_point_without_normal}},
                  {}};
  Section new_node{{{"distance_m", &s.new_node_distance_m, 0.0, 100.0, true},
                    {"rotation_rad", &s.new_node_rotation_rad, 0.0, kPi, true},
                    {"max_sigma_m", &s.new_node_max_sigma_m, 0.0, 100.0, true},
                    {"max_sigma_rad", &s.new_node_max_sigma_rad, 0.0, kPi, true},
                    {"min_overlap_ratio", &s.new_node_min_overlap_ratio, 0.0, 1.0}},
                   {}};
  Section reloc{{{"enabled", &s.relocalize},
                 {"radius_m", &s.reloc_radius_m, 0.0, 100.0},
                 {"max_candidates", &s.reloc_max_candidates, 0, 1000},
                 {"min_overlap_ratio", &s.reloc_min_overlap_ratio, 0.0, 1.0},
                 {"old_node_gap", &s.reloc_old_node_gap, 1, 1000000},
                 {"old_radius_m", &s.reloc_old_radius_m, 0.0, 100.0},
                 {"old_window_m", &s.reloc_old_window_m, 0.0, 10.0, true},
                 {"old_window_rad", &s.reloc_old_window_rad, 0.0, kPi, true},
                 {"retry_after_nodes", &s.reloc_retry_after_nodes, 0, 1000000}},
                {}};
  Section fallback{{{"enabled", &s.correlative_fallback},
                    {"window_m", &s.correlative_window_m, 0.0, 10.0, true},
                    {"window_rad", &s.correlative_window_rad, 0.0, kPi, true}},
                   {}};
  Section bridge{{{"enabled", &s.odometry_bridges_failures},
                  {"sigma_floor_m", &s.odometry_sigma_floor_m, 0.0, 10.0, true},
                  {"sigma_per_m", &s.odometry_sigma_per_m, 0.0, 10.0},
                  {"sigma_m_per_rad", &s.odometry_sigma_m_per_rad, 0.0, 10.0},
                  {"sigma_floor_rad", &s.odometry_sigma_floor_rad, 0.0, kPi, true},
                  {"sigma_rad_per_rad", &s.odometry_sigma_rad_per_rad, 0.0, 10.0},
                  {"sigma_rad_per_m", &s.odometry_sigma_rad_per_m, 0.0, 10.0}},
                 {}};
  Section gate{{{"translation_m", &s.odometry_gate_m, 0.0, 100.0},
                {"rotation_rad", &s.odometry_gate_rad, 0.0, kPi},
                {"unsettled", &s.odometry_gate_unsettled}},
               {}};
  auto& mn = s.motion_noise;
  Section prior_section{{{"gate_chi2", &s.prior_gate_chi2, 0.0, 1e6},
                 {"noise_rate", &s.prior_noise_rate, 0.0, 1.0},
                 {"motion_sigma_floor_m", &mn.floor_m, 0.0, 10.0, true},
                 {"motion_sigma_per_m", &mn.per_m, 0.0, 10.0},
                 {"motion_sigma_m_per_rad", &mn.m_per_rad, 0.0, 10.0},
                 {"motion_sigma_floor_rad", &mn.floor_rad, 0.0, kPi, true},
                 {"motion_sigma_rad_per_rad", &mn.rad_per_rad, 0.0, 10.0},
                 {"motion_sigma_rad_per_m", &mn.rad_per_m, 0.0, 10.0}},
                {}};
  auto& sm = s.scan_to_map_options;
  Section scan_to_map{{{"enabled", &s.scan_to_map},
                       {"step_m", &s.scan_to_map_step_m, 0.0, 100.0},
                       {"step_rad", &s.scan_to_map_step_rad, 0.0, kPi},
                       {"nodes", &s.local_map_nodes, 1, 1000},
                       {"radius_m", &s.local_map_radius_m, 0.0, 1000.0},
                       {"resolution_m", &sm.search.resolution_m, 0.01, 1.0},
                       {"min_score", &sm.min_score, 0.0, 1.0},
                       {"point_to_point", &sm.point_to_point},
                       {"sigmas", &sm.window.sigmas, 0.5, 100.0},
                       {"max_window_m", &sm.window.max_m, 0.0, 100.0},
                       {"max_window_rad", &sm.window.max_rad, 0.0, 3.15}},
                      {}};
  return Section{
      {{"motion_prior", &prior, 0, 0, false, {"auto", "none", "constant_velocity", "odometry"}},
       {"lost_after_failures", &s.lost_after_failures, 1, 100000},
       {"degenerate_keeps_prediction", &s.degenerate_keeps_prediction},
       {"near_degenerate_decades", &s.near_degenerate_decades, 0.0, 6.0}},
      {{"matcher", matcher},
       {"new_node", new_node},
       {"relocalization", reloc},
       {"correlative_fallback", fallback},
       {"odometry_bridge", bridge},
       {"odometry_gate", gate},
       {"prior", prior_section},
       {"scan_to_map", scan_to_map}}};
}

Section MapSection(SlamConfig& c) {
  return Section{{{"resolution_m", &c.map.resolution_m, 0.001, 10.0},
                  {"max_range_m", &c.map.max_range_m, 0.0, 1000.0, true},
                  {"margin_m", &c.map_margin_m, 0.0, 100.0},
                  {"max_megapixels", &c.map_max_megapixels, 0.01, 10000.0},
                  {"clear_no_echo_beams", &c.map.clear_no_echo_beams},
                  {"occupied_probability", &c.map.occupied_probability, 0.5, 1.0},
                  {"free_probability", &c.map.free_probability, 0.0, 0.5}},
                 {}};
}

}  // namespace

const char* MotionPriorName(slam::MotionPrior p) {
  switch (p) {
    case slam::MotionPrior::kOdometry: return "odometry";
    case slam::MotionPrior::kConstantVelocity: return "constant_velocity";
    case slam::MotionPrior::kNone: return "none";
  }
  return "none";
}

std::optional<slam::MotionPrior> ParseMotionPrior(const std::string& name) {
  if (name == "none") return slam::MotionPrior::kNone;
  if (name == "constant_velocity") return slam::MotionPrior::kConstantVelocity;
  if (name == "odometry") return slam::MotionPrior::kOdometry;
  return std::nullopt;
}

SlamConfig DefaultSlamConfig() {
  SlamConfig c;
  // Real lasers report "no return" for glass, black surfaces and open space alike, so a beam
  // without echo clears nothing by default; echoes are used up to 30 m.
  c.map.max_range_m = 30.0;
  c.map.clear_no_echo_beams = false;
  // Other robots are narrow blobs in front of the walls (the simulator's are about 0.6 m
  // across); where there are other robots (ChooseForInput) they are left out of matching.
  c.slam.matcher.model.drop_blobs_narrower_than_m = 0.8;
  return c;
}

SlamConfig ChooseForInput(SlamConfig c, const InputKind& input) {
  if (c.motion_prior_auto) {
    c.slam.motion_prior =
        input.real_odometry ? slam::MotionPrior::kOdometry : slam::MotionPrior::kConstantVelocity;
  }
  if (input.robots < 2) c.slam.matcher.model.drop_blobs_narrower_than_m = 0.0;
  return c;
}

Section SlamConfigSection(SlamConfig& c, std::string& prior) {
  slam::LoopClosureOptions& lc = c.loop_closure;
  Section loop{{{"enabled", &c.close_loops},
                {"min_node_gap", &lc.min_node_gap, 1, 1000000},
                {"max_node_distance_m", &lc.max_node_distance_m, 0.0, 100.0, true},
                {"max_correction_m", &lc.max_correction_m, 0.0, 100.0, true},
                {"search_window_m", &lc.search_window_m, 0.0, 10.0, true},
                {"search_window_rad", &lc.search_window_rad, 0.0, 3.2, true},
                {"min_overlap_ratio", &lc.min_overlap_ratio, 0.0, 1.0},
                {"max_match_from_guess_m", &lc.max_match_from_guess_m, 0.0, 100.0, true},
                {"max_pairs_per_landmark", &lc.max_pairs_per_landmark, 1, 1000},
                {"loss_scale", &lc.loss_scale, 0.0, 1e6},
                {"covariance_floor_m", &lc.covariance_floor_m, 0.0, 10.0},
                {"covariance_floor_rad", &lc.covariance_floor_rad, 0.0, 3.2},
                {"proximity", &lc.proximity},
                {"proximity_stride", &lc.proximity_stride, 1, 1000},
                {"proximity_passes", &lc.proximity_passes, 1, 100},
                {"online_every_nodes", &c.online_every_nodes, -1, 1000000},
                {"online_proximity", &c.online_proximity},
                {"proximity_min_node_gap", &lc.proximity_min_node_gap, 1, 1000000},
                {"proximity_radius_m", &lc.proximity_radius_m, 0.0, 100.0, true},
                {"proximity_radius_per_median_range", &lc.proximity_radius_per_median_range, 0.0,
                 100.0},
                {"proximity_max_heading_rad", &lc.proximity_max_heading_rad, 0.0, 3.2},
                {"proximity_window_m", &lc.proximity_window_m, 0.0, 10.0, true},
                {"proximity_window_rad", &lc.proximity_window_rad, 0.0, 3.2, true},
                {"proximity_max_window_m", &lc.proximity_max_window_m, 0.0, 100.0},
                {"proximity_max_window_rad", &lc.proximity_max_window_rad, 0.0, 3.2},
                {"proximity_drift_sigmas", &lc.proximity_drift_sigmas, 0.1, 100.0},
                {"proximity_min_score", &lc.proximity_min_score, 0.0, 1.0},
                {"proximity_ambiguity_ratio", &lc.proximity_ambiguity_ratio, 0.0, 1.0},
                {"proximity_ambiguity_radius_m", &lc.proximity_ambiguity_radius_m, 0.0, 10.0},
                {"gate_chi2", &lc.gate_chi2, 0.0, 1e6},
                {"proximity_consensus", &lc.proximity_consensus},
                {"proximity_consensus_nodes", &lc.proximity_consensus_nodes, 1, 1000000},
                {"proximity_consensus_m", &lc.proximity_consensus_m, 0.0, 100.0},
                {"proximity_consensus_rad", &lc.proximity_consensus_rad, 0.0, 3.2},
                {"audit_max_sigma", &lc.audit_max_sigma, 0.0, 1e6}},
               {}};
  return Section{{},
                 {{"slam", SlamSection(c.slam, prior)},
                  {"map", MapSection(c)},
                  {"loop_closure", loop}}};
}

Result<SlamConfig> LoadSlamConfig(const std::string& yaml_path) {
  auto loaded = LoadYamlFile(yaml_path);
  if (!loaded) return loaded.error();
  const YAML::Node& root = *loaded;
  SlamConfig c = DefaultSlamConfig();
  std::string prior = c.motion_prior_auto ? "auto" : MotionPriorName(c.slam.motion_prior);
  try {
    if (root.IsNull()) return c;
    if (!root.IsMap()) {
      return Error{"expected a mapping with 'slam', 'map' and/or 'loop_closure'", yaml_path};
    }
    if (Status s = ReadSection(root, yaml_path, SlamConfigSection(c, prior)); !s) return s.error();
  } catch (const YAML::Exception& e) {
    return Error{e.what(), yaml_path};
  }
  c.motion_prior_auto = prior == "auto";
  if (!c.motion_prior_auto) c.slam.motion_prior = *ParseMotionPrior(prior);  // checked choices
  if (c.slam.matcher.final_gate_m > c.slam.matcher.initial_gate_m) {
    return Error{"final_gate_m must not exceed initial_gate_m", yaml_path + ": slam.matcher"};
  }
  if (c.map.free_probability >= c.map.occupied_probability) {
    return Error{"free_probability must be below occupied_probability", yaml_path + ": map"};
  }
  return c;
}

std::string WriteSlamConfig(const SlamConfig& config) {
  SlamConfig c = config;
  std::string prior = c.motion_prior_auto ? "auto" : MotionPriorName(c.slam.motion_prior);
  return WriteSection(SlamConfigSection(c, prior));
}

}  // namespace manifold::config
