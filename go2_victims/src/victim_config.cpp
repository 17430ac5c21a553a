#include <go2_victims/victim_config.h>

namespace go2_victims {

namespace {

// Reads what is set (a wrong type throws, naming the parameter); ranges are checked by
// the configs' validate() afterwards, with the full parameter name.
void getD(const go2_params::ParamSource& s, const std::string& n, double& v) {
  s.getDouble(n, v);
}
void getI(const go2_params::ParamSource& s, const std::string& n, int& v) {
  s.getInt(n, v);
}

void readRange(const go2_params::ParamSource& s, const std::string& ns, HsvRange& r) {
  getD(s, ns + "hue_min_deg", r.hue_min_deg);
  getD(s, ns + "hue_max_deg", r.hue_max_deg);
  getD(s, ns + "sat_min", r.sat_min);
  getD(s, ns + "sat_max", r.sat_max);
  getD(s, ns + "val_min", r.val_min);
}

}  // namespace

VictimConfig readVictimConfig(const go2_params::ParamSource& s) {
  VictimConfig c;
  DetectorConfig& d = c.detector;
  readRange(s, "detector/body/", d.body);
  readRange(s, "detector/head/", d.head);
  getI(s, "detector/min_blob_area_px", d.min_blob_area_px);
  getD(s, "detector/min_valid_depth_fraction", d.min_valid_depth_fraction);
  getD(s, "detector/max_range_m", d.max_range_m);
  getD(s, "detector/depth_split_m", d.depth_split_m);
  getI(s, "detector/head_search_px", d.head_search_px);
  getI(s, "detector/min_head_area_px", d.min_head_area_px);
  getD(s, "detector/head_depth_tolerance_m", d.head_depth_tolerance_m);
  getI(s, "detector/border_margin_px", d.border_margin_px);
  getD(s, "detector/centre_offset_m", d.centre_offset_m);
  getD(s, "detector/area_scale_px", d.area_scale_px);
  getD(s, "detector/full_confidence_range_m", d.full_confidence_range_m);
  getD(s, "detector/no_head_factor", d.no_head_factor);

  TrackerConfig& t = c.tracker;
  getD(s, "tracker/gating_radius_m", t.gating_radius_m);
  getD(s, "tracker/prior_log_odds", t.prior_log_odds);
  getD(s, "tracker/hit_log_odds", t.hit_log_odds);
  getD(s, "tracker/head_log_odds", t.head_log_odds);
  getD(s, "tracker/headless_log_odds", t.headless_log_odds);
  getD(s, "tracker/headless_range_m", t.headless_range_m);
  getD(s, "tracker/headless_max_log_odds", t.headless_max_log_odds);
  getD(s, "tracker/miss_log_odds", t.miss_log_odds);
  getD(s, "tracker/negative_min_range_m", t.negative_min_range_m);
  getD(s, "tracker/negative_max_range_m", t.negative_max_range_m);
  getI(s, "tracker/image_margin_px", t.image_margin_px);
  getD(s, "tracker/occlusion_margin_m", t.occlusion_margin_m);
  getD(s, "tracker/min_log_odds", t.min_log_odds);
  getD(s, "tracker/max_log_odds", t.max_log_odds);
  getD(s, "tracker/confirm_log_odds", t.confirm_log_odds);
  getI(s, "tracker/min_observations", t.min_observations);
  getD(s, "tracker/min_span_s", t.min_span_s);
  getI(s, "tracker/min_head_observations", t.min_head_observations);
  getD(s, "tracker/max_confirm_range_m", t.max_confirm_range_m);
  getD(s, "tracker/reject_log_odds", t.reject_log_odds);
  getD(s, "tracker/inspect_range_m", t.inspect_range_m);
  getD(s, "tracker/position_max_weight", t.position_max_weight);

  // Range checks with the source's full names ("/victims/tracker/min_span_s").
  d.validate(s.fullName("detector") + "/");
  t.validate(s.fullName("tracker") + "/");
  return c;
}

}  // namespace go2_victims
