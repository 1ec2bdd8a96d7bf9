<?xml version="1.0" encoding="UTF-8"?>
<!-- The block-kinds comparison on the swarm-sized diamond |x| + |y| <= 20 (841
     cells, share/shapes/diamond-20.shape) with its seed on the west tip, 840 free
     blocks in a 101 x 101 ft arena, shorter sensor ranges. Kinds: set
     structure.plugin. tests/integration/block_kinds_large.py builds it with every
     kind (VES_LONG_TESTS=1; hours on two cores). -->
<scenario name="kinds-diamond-20">
  <run seed="1" frames-max="10000000"/>
  <world plugin="construction" arena-width="101" arena-depth="101" wall-height="10"/>
  <blocks count="840"/>
  <shape file="diamond-20.shape" seed="0,20"/>
  <structure plugin="communicating-blocks"/>
  <agents count="24">
    <controller plugin="builder"/>
    <avoidance plugin="vff"/>
    <sensor label="hold" plugin="hold" length="1.6"/>
    <sensor label="block" plugin="colour-detector" colour="white" range="30" sense-while="!hold"/>
    <sensor label="site" plugin="colour-detector" colour="dark-grey" range="60" hold-frames="600" sense-while="hold"/>
    <sensor label="obstacle" plugin="sonar-ring" rays="18" range="10"/>
    <sensor label="perimeter" plugin="perimeter" length="0.2"/>
  </agents>
</scenario>
