<?xml version="1.0" encoding="UTF-8"?>
<!-- The thesis test case (chapter 4): 24 free blocks build the diamond
     |x| + |y| <= 3 around a seed block in the middle of a 51 x 51 ft arena.
     Sensing, avoidance and the rules follow the 2008 plugin that produced
     the thesis's data (vff mode="2008", the default; the block detector
     sweeps only empty-handed, the site detector only when carrying; start
     positions on the 2008 grid, placement="2008"; the slow zone only when
     carrying near the site, slow-zone="site" slow-radius="1.614"; a
     detector's target lives for one trip, target-rule="trip"): see
     share/doc/fidelity.md for each difference from the thesis's text, and
     for the plugins' own defaults, which these three override. -->
<scenario name="thesis-testcase">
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
    <sensor label="block" plugin="colour-detector" colour="white" range="70" rate="0.2" step="1.12"
            sense-while="!hold" target-rule="trip"/>
    <sensor label="site" plugin="colour-detector" colour="dark-grey" range="36.06" rate="0.2" step="1.12" hold-frames="600"
            sense-while="hold" target-rule="trip"/>
    <sensor label="obstacle" plugin="sonar-ring" rays="18" range="72.12"/>
    <sensor label="perimeter" plugin="perimeter" length="0.2"/>
  </agents>
</scenario>
