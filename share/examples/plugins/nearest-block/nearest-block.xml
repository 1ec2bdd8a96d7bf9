<?xml version="1.0" encoding="UTF-8"?>
<!-- The thesis test case with the builder's block sensor replaced by the
     nearest-block beacon. With the radius set to 0 (ves run ... with
     set agents.sensor[block].radius=0) nothing is ever found, so nothing is built. -->
<scenario name="nearest-block">
  <run seed="1" frames-max="100000"/>
  <world plugin="construction"/>
  <blocks count="24"/>
  <shape file="diamond-3.shape"/>
  <structure plugin="communicating-blocks"/>
  <agents count="4">
    <controller plugin="builder"/>
    <avoidance plugin="vff"/>
    <sensor label="hold" plugin="hold"/>
    <sensor label="block" plugin="nearest-block" radius="70"/>
    <sensor label="site" plugin="colour-detector" colour="dark-grey" range="36.06" hold-frames="600"/>
    <sensor label="obstacle" plugin="sonar-ring"/>
    <sensor label="perimeter" plugin="perimeter"/>
  </agents>
</scenario>
