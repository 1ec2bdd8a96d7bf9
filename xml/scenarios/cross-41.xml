<?xml version="1.0" encoding="UTF-8"?>
<!-- Not the diamond, not 51 ft: a 46-cell plus sign with two-cell-wide arms,
     seed off centre, inline in the scenario, in a 41 x 41 ft arena. -->
<scenario name="cross-41">
  <run seed="1" frames-max="300000"/>
  <world plugin="construction" arena-width="41" arena-depth="41" wall-height="41"/>
  <blocks count="50"/>
  <shape>
    <row>.....##.....</row>
    <row>.....##.....</row>
    <row>.....##.....</row>
    <row>....####....</row>
    <row>############</row>
    <row>#####S######</row>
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
