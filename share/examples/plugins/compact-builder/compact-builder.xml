<?xml version="1.0" encoding="UTF-8"?>
<!-- The thesis test case built by four compact builders. They have none of
     the built-in builder's escapes, so they use VFF as the thesis words it
     (mode="thesis-text"): with the 2008 rules, which keep the course the
     physics left, four of them can jam for good (seed 2 does). -->
<scenario name="compact-builder">
  <run seed="1" frames-max="100000"/>
  <world plugin="construction"/>
  <blocks count="24"/>
  <shape file="diamond-3.shape"/>
  <structure plugin="communicating-blocks"/>
  <agents count="4">
    <controller plugin="compact-builder"/>
    <avoidance plugin="vff" mode="thesis-text"/>
    <sensor label="hold" plugin="hold"/>
    <sensor label="block" plugin="colour-detector" colour="white" range="70"/>
    <sensor label="site" plugin="colour-detector" colour="dark-grey" range="36.06" hold-frames="600"/>
    <sensor label="obstacle" plugin="sonar-ring"/>
    <sensor label="perimeter" plugin="perimeter"/>
  </agents>
</scenario>
