<?xml version="1.0" encoding="UTF-8"?>
<!-- The block-kinds comparison on the thesis diamond: the thesis test case
     with the seed moved to the diamond's west tip, because inert blocks need
     it on the outline (robots count their way from it). Every kind runs this
     file: change the structure with set structure.plugin=inert, labelled,
     relabelable or communicating-blocks (share/doc/block-kinds.md). -->
<scenario name="kinds-diamond">
  <description>Werfel's four block kinds, same robots, same blueprint, same separation rule.</description>
  <run seed="1" timestep="0.016666666666666666" frames-max="300000"/>
  <world plugin="construction" arena-width="51" arena-depth="51" wall-height="51" friction="0.5"
         clearance="1.6" spacing="1.1"/>
  <blocks count="24" size="1" mass="1" friction="0.5" restitution="0"/>
  <shape file="diamond-3.shape" seed="0,3"/>
  <structure plugin="communicating-blocks"/>
  <agents count="12" size="1" mass="1">
    <controller plugin="builder" speed="4" follow-speed="2" slow-speed="1"/>
    <avoidance plugin="vff" sensor="obstacle" repulsion="1" wall-follow-angle="145"/>
    <sensor label="hold" plugin="hold" length="1.6"/>
    <sensor label="block" plugin="colour-detector" colour="white" range="70" rate="0.2" step="1.12"
            sense-while="!hold"/>
    <sensor label="site" plugin="colour-detector" colour="dark-grey" range="36.06" rate="0.2" step="1.12" hold-frames="600"
            sense-while="hold"/>
    <sensor label="obstacle" plugin="sonar-ring" rays="18" range="72.12"/>
    <sensor label="perimeter" plugin="perimeter" length="0.2"/>
  </agents>
</scenario>
