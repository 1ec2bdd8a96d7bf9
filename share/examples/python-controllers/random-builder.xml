<?xml version="1.0" encoding="UTF-8"?>
<!-- The thesis's test case (xml/scenarios/thesis-testcase.xml: 24 agents, a
     diamond of 25 blocks, Communicating Blocks) with a random-search builder
     written in Python (random_builder.py, beside this file). The world's
     devices (position, drive, gripper) come with every agent; the detectors,
     the hold sensor and the perimeter rays are the thesis's. -->
<scenario name="random-builder-python">
  <description>A random-search builder in Python: wander, fetch a block, wander, attach it where it touches.</description>
  <run seed="1" timestep="0.016666666666666666" frames-max="60000"/>
  <world plugin="construction" arena-width="51" arena-depth="51" wall-height="51" friction="0.5"
         clearance="1.6" spacing="1.1"/>
  <blocks count="24" size="1" mass="1" friction="0.5" restitution="0"/>
  <shape file="diamond-3.shape"/>
  <structure plugin="communicating-blocks" hop-latency="0"/>
  <agents count="24" size="1" mass="1">
    <controller plugin="python" script="random_builder.py" speed="4" wobble="2"/>
    <sensor label="hold" plugin="hold" length="1.6"/>
    <sensor label="block" plugin="colour-detector" colour="white" range="70" rate="0.2" step="1.12"
            sense-while="!hold"/>
    <sensor label="site" plugin="colour-detector" colour="dark-grey" range="36.06" rate="0.2" step="1.12" hold-frames="600"
            sense-while="hold"/>
    <sensor label="perimeter" plugin="perimeter" length="0.2"/>
  </agents>
</scenario>
