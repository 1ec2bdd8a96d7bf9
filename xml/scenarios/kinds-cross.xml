<?xml version="1.0" encoding="UTF-8"?>
<!-- The block-kinds comparison on cross-41 (the 46-cell plus sign in a
     41 x 41 ft arena) with the seed at the west end of the middle row, on the
     outline, as inert blocks need. Kinds: set structure.plugin. -->
<scenario name="kinds-cross">
  <run seed="1" frames-max="400000"/>
  <world plugin="construction" arena-width="41" arena-depth="41" wall-height="41"/>
  <blocks count="50"/>
  <shape seed="0,5">
    <row>.....##.....</row>
    <row>.....##.....</row>
    <row>.....##.....</row>
    <row>....####....</row>
    <row>############</row>
    <row>############</row>
    <row>....####....</row>
    <row>....####....</row>
    <row>.....##.....</row>
    <row>.....##.....</row>
  </shape>
  <structure plugin="communicating-blocks"/>
  <agents count="12">
    <controller plugin="builder"/>
    <avoidance plugin="vff"/>
    <sensor label="hold" plugin="hold"/>
    <sensor label="block" plugin="colour-detector" colour="white" range="58" sense-while="!hold"/>
    <sensor label="site" plugin="colour-detector" colour="dark-grey" range="29" hold-frames="600" sense-while="hold"/>
    <sensor label="obstacle" plugin="sonar-ring" range="58"/>
    <sensor label="perimeter" plugin="perimeter"/>
  </agents>
</scenario>
