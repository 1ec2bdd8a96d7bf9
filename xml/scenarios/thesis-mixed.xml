<?xml version="1.0" encoding="UTF-8"?>
<!-- The thesis test case with a heterogeneous swarm (the thesis's Future
     Research: "a heterogeneous mix of agents with different capabilities"):
     12 far-sighted builders (block sensor 70 ft, the test case's) and 12
     short-sighted ones (20 ft), otherwise alike. Each group is named, so its
     parameters have paths of their own: agents[near].sensor[block].range. -->
<scenario name="thesis-mixed">
  <description>Communicating Blocks with two groups of builders of different block-sensor ranges.</description>
  <run seed="1" timestep="0.016666666666666666" frames-max="200000"/>
  <world plugin="construction" arena-width="51" arena-depth="51" wall-height="51" friction="0.5"
         clearance="1.6" spacing="1.1" placement="2008"/>
  <blocks count="24" size="1" mass="1" friction="0.5" restitution="0"/>
  <shape file="diamond-3.shape"/>
  <structure plugin="communicating-blocks" hop-latency="0"/>
  <agents name="far" count="12" size="1" mass="1">
    <controller plugin="builder" speed="4" follow-speed="2" slow-speed="1" slow-zone="site" slow-radius="1.614"/>
    <avoidance plugin="vff" sensor="obstacle" repulsion="1" wall-follow-angle="145"/>
    <sensor label="hold" plugin="hold" length="1.6"/>
    <sensor label="block" plugin="colour-detector" colour="white" range="70" rate="0.2" step="1.12" sense-while="!hold" target-rule="trip"/>
    <sensor label="site" plugin="colour-detector" colour="dark-grey" range="36.06" rate="0.2" step="1.12" hold-frames="600"
            sense-while="hold" target-rule="trip"/>
    <sensor label="obstacle" plugin="sonar-ring" rays="18" range="72.12"/>
    <sensor label="perimeter" plugin="perimeter" length="0.2"/>
  </agents>
  <agents name="near" count="12" size="1" mass="1">
    <controller plugin="builder" speed="4" follow-speed="2" slow-speed="1" slow-zone="site" slow-radius="1.614"/>
    <avoidance plugin="vff" sensor="obstacle" repulsion="1" wall-follow-angle="145"/>
    <sensor label="hold" plugin="hold" length="1.6"/>
    <sensor label="block" plugin="colour-detector" colour="white" range="20" rate="0.2" step="1.12" sense-while="!hold" target-rule="trip"/>
    <sensor label="site" plugin="colour-detector" colour="dark-grey" range="36.06" rate="0.2" step="1.12" hold-frames="600"
            sense-while="hold" target-rule="trip"/>
    <sensor label="obstacle" plugin="sonar-ring" rays="18" range="72.12"/>
    <sensor label="perimeter" plugin="perimeter" length="0.2"/>
  </agents>
</scenario>
