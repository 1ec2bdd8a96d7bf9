<?xml version="1.0" encoding="UTF-8"?>
<!-- A shape with holes (letter-a.shape, 66 cells), built by ordered-holes: the
     thesis case's arena, robots and sensors, with 71 free blocks. -->
<scenario name="holes-letter-a">
  <run seed="1" frames-max="400000"/>
  <world plugin="construction" arena-width="51" arena-depth="51" wall-height="51"/>
  <blocks count="71"/>
  <shape file="letter-a.shape"/>
  <structure plugin="ordered-holes"/>
  <agents count="12">
    <controller plugin="builder"/>
    <avoidance plugin="vff"/>
    <sensor label="hold" plugin="hold" length="1.6"/>
    <sensor label="block" plugin="colour-detector" colour="white" range="70" sense-while="!hold"/>
    <sensor label="site" plugin="colour-detector" colour="dark-grey" range="36.06" hold-frames="600" sense-while="hold"/>
    <sensor label="obstacle" plugin="sonar-ring" rays="18" range="72.12"/>
    <sensor label="perimeter" plugin="perimeter" length="0.2"/>
  </agents>
</scenario>
