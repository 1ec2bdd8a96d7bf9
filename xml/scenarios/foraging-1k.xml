<?xml version="1.0" encoding="UTF-8"?>
<!-- foraging.xml at 50 times the size, for throughput: 1,000 foot-bots at the
     example's density. Every length is scaled by sqrt(50) = 7.07 (arena 27.58 m
     inside, the nest the strip west of x = -7.07 m along the west wall, the
     food region, the lights' places and heights, and their intensity, so each
     robot sees the light field it would see at that place in the example); the
     robots, food items (750 of them, radius 0.1 m) and rules are the example's. -->
<scenario name="foraging-1k">
  <description>Foot-bot foraging with 1,000 robots, the example's density.</description>
  <run seed="1" timestep="0.1" frames-max="5000"/>
  <world plugin="foraging" arena-width="27.577" arena-depth="27.577" wall-thickness="0.1" wall-height="0.5" grid-cell="0.5"/>
  <nest region="-13.788 -13.788 -7.071 13.788"/>
  <food items="750" radius="0.1" region="-6.364 -12.021 12.021 12.021" energy-per-item="1000" energy-per-walking-robot="1"/>
  <light x="-14.142" y="-10.607" z="7.071" intensity="21.213" colour="yellow"/>
  <light x="-14.142" y="-3.536" z="7.071" intensity="21.213" colour="yellow"/>
  <light x="-14.142" y="3.536" z="7.071" intensity="21.213" colour="yellow"/>
  <light x="-14.142" y="10.607" z="7.071" intensity="21.213" colour="yellow"/>
  <agents count="1000" size="0.170073516" mass="1.6">
    <controller plugin="foraging"/>
    <place region="-13.788 -13.788 -7.071 13.788"/>
  </agents>
  <render camera="top" width="1024" height="1024"/>
</scenario>
