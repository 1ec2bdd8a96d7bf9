<?xml version="1.0" encoding="UTF-8"?>
<!-- foraging.xml with two kinds of robot in one swarm: ten that listen to
     robots coming back (the social rule on) and ten that do not. Each
     group's food (items_delivered) and chances are reported per group. -->
<scenario name="foraging-social">
  <description>Foot-bot foraging, half the swarm with the social rule and half without.</description>
  <run seed="1" timestep="0.1" frames-max="5000"/>
  <world plugin="foraging" arena-width="3.9" arena-depth="3.9" wall-thickness="0.1" wall-height="0.5"/>
  <nest region="-1.95 -1.95 -1 1.95"/>
  <food items="15" radius="0.1" region="-0.9 -1.7 1.7 1.7"/>
  <light x="-2" y="-1.5" z="1" intensity="3"/>
  <light x="-2" y="-0.5" z="1" intensity="3"/>
  <light x="-2" y="0.5" z="1" intensity="3"/>
  <light x="-2" y="1.5" z="1" intensity="3"/>
  <agents name="social" count="10" size="0.170073516" mass="1.6">
    <controller plugin="foraging" social-rule="true"/>
    <place region="-1.95 -1.95 -1 1.95"/>
  </agents>
  <agents name="solitary" count="10" size="0.170073516" mass="1.6">
    <controller plugin="foraging" social-rule="false"/>
    <place region="-1.95 -1.95 -1 1.95"/>
  </agents>
  <render camera="top" width="1024" height="1024"/>
</scenario>
