<?xml version="1.0" encoding="UTF-8"?>
<!-- The thesis test case with cameras instead of ray colour detectors: each
     builder finds free blocks and the structure in 64 x 48 pictures of its own
     view (60 degrees across, one every 6 frames), rendered off-screen with
     OSMesa; everything else as thesis-testcase.xml (the 2008 placement and
     slow zone; target-rule is the colour detector's and the camera has no
     such option: it keeps a target as the detector's default does). -->
<scenario name="thesis-camera">
  <description>Communicating Blocks with the separation rule; builder agents with VFF/WFM avoidance.</description>
  <run seed="1" timestep="0.016666666666666666" frames-max="200000"/>
  <world plugin="construction" arena-width="51" arena-depth="51" wall-height="51" friction="0.5"
         clearance="1.6" spacing="1.1" placement="2008"/>
  <blocks count="24" size="1" mass="1" friction="0.5" restitution="0"/>
  <shape file="diamond-3.shape"/>
  <structure plugin="communicating-blocks" hop-latency="0"/>
  <agents count="24" size="1" mass="1">
    <controller plugin="builder" speed="4" follow-speed="2" slow-speed="1" slow-zone="site" slow-radius="1.614"/>
    <avoidance plugin="vff" sensor="obstacle" repulsion="1" wall-follow-angle="145"/>
    <sensor label="hold" plugin="hold" length="1.6"/>
    <sensor label="block" plugin="camera" colour="white" range="70"
            sense-while="!hold"/>
    <sensor label="site" plugin="camera" colour="dark-grey" range="36.06" hold-frames="600"
            sense-while="hold"/>
    <sensor label="obstacle" plugin="sonar-ring" rays="18" range="72.12"/>
    <sensor label="perimeter" plugin="perimeter" length="0.2"/>
  </agents>
</scenario>
