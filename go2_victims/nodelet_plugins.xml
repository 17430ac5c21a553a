<library path="lib/libgo2_victims_nodelet">
  <class name="go2_victims/VictimNodelet" type="go2_victims::VictimNodelet"
         base_class_type="nodelet::Nodelet">
    <description>Victim node: colour + depth camera frames -> cues (detector) -> tracks
      (conservative confirmation); victims/cues, victims/tracks, victims/markers, ~stats.</description>
  </class>
</library>
