# Every parameter of the victim node with its default (loaded by launch/victims.launch into
# the node's private namespace; the in-process mission runner reads the same file with
# go2_params::YamlParamSource + go2_victims::readVictimConfig). Checks: README.md.

# Node (ROS side only).
map_frame: map          # frame of cues and tracks
lockstep: false         # ack every processed camera frame on sim/lockstep_ack (frame_id victims)
lockstep_name: victims  # consumer name in the ack (the sim's {name: victims, trigger: camera})
sync_queue_size: 10     # colour/depth/camera_info exact-stamp synchroniser queue
lockstep_tf_wait_s: 5.0 # lockstep: wall seconds a frame waits for its tf before it is skipped

detector:
  body:                 # clothing: high-visibility orange (0.95, 0.40, 0.05): hue 23 deg, sat 0.95
    hue_min_deg: 8.0
    hue_max_deg: 38.0
    sat_min: 0.75
    sat_max: 1.0
    val_min: 0.10
  head:                 # skin tones: hue 12..21 deg, sat 0.33..0.51 (boxes: 31 deg; grey: sat <= 0.12)
    hue_min_deg: -10.0
    hue_max_deg: 26.0
    sat_min: 0.20
    sat_max: 0.62
    val_min: 0.08
  min_blob_area_px: 25
  min_valid_depth_fraction: 0.2
  max_range_m: 9.0
  depth_split_m: 0.3
  head_search_px: 3
  min_head_area_px: 4
  head_depth_tolerance_m: 1.2
  border_margin_px: 1
  centre_offset_m: 0.15
  area_scale_px: 300.0
  full_confidence_range_m: 3.0
  no_head_factor: 0.4

tracker:
  gating_radius_m: 1.0
  prior_log_odds: -1.0
  hit_log_odds: 0.6
  head_log_odds: 0.8
  headless_log_odds: 0.5
  headless_range_m: 4.0
  headless_max_log_odds: 1.0
  miss_log_odds: 0.4
  negative_min_range_m: 0.5
  negative_max_range_m: 6.0
  image_margin_px: 8
  occlusion_margin_m: 0.5
  min_log_odds: -6.0
  max_log_odds: 8.0
  confirm_log_odds: 2.0
  min_observations: 5
  min_span_s: 1.0
  min_head_observations: 3
  max_confirm_range_m: 5.0
  reject_log_odds: -2.0
  inspect_range_m: 4.0
  position_max_weight: 30.0
