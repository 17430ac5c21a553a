<library path="lib/libgo2_mapping_nodelet">
  <class name="go2_mapping/OctomapServerNodelet" type="go2_mapping::OctomapServerNodelet"
         base_class_type="nodelet::Nodelet">
    <description>OctoMap server: points -> OcTree, projected_map, coverage_map, terrain_map,
      occupied_cells_vis_array; services ~reset and ~save_map.</description>
  </class>
</library>
