<?xml version="1.0" encoding="UTF-8"?>
<!-- A construction swarm: 10,000 builders with the thesis case's plugins build
     the diamond |x| + |y| <= 20 (841 cells) in a 600 x 600 ft arena strewn with
     10,000 free blocks. One agent and one free block per 36 ft^2 of floor (the
     thesis case has one of each per 108 ft^2). Sensor ranges are shortened from
     the thesis's whole-arena 70 ft, as a swarm's would be: blocks are seen
     within 20 ft, the structure within 40 ft, obstacles within 8 ft. -->
<scenario name="swarm-10k">
  <description>10,000 Communicating Blocks builders with VFF/WFM avoidance in a large arena.</description>
  <run seed="1" timestep="0.016666666666666666" frames-max="2000" physics-regions="8"/>
  <world plugin="construction" arena-width="600" arena-depth="600" wall-height="4" friction="0.5"
         clearance="1.6" spacing="1.1" grid-cell="2"/>
  <blocks count="10000" size="1" mass="1" friction="0.5" restitution="0"/>
  <shape file="diamond-20.shape"/>
  <structure plugin="communicating-blocks" hop-latency="0"/>
  <agents count="10000" size="1" mass="1">
    <controller plugin="builder" speed="4" follow-speed="2" slow-speed="1"/>
    <avoidance plugin="vff" sensor="obstacle" repulsion="1" wall-follow-angle="145"/>
    <sensor label="hold" plugin="hold" length="1.6"/>
    <sensor label="block" plugin="colour-detector" colour="white" range="20" rate="0.2" step="1.12"/>
    <sensor label="site" plugin="colour-detector" colour="dark-grey" range="40" rate="0.2" step="1.12" hold-frames="600"/>
    <sensor label="obstacle" plugin="sonar-ring" rays="18" range="8"/>
    <sensor label="perimeter" plugin="perimeter" length="0.2"/>
  </agents>
  <render camera="top" width="1024" height="1024"/>
</scenario>
