<?xml version="1.0" encoding="UTF-8"?>
<!-- xml/scenarios/foraging.xml with a simple forager written in Python
     (foraging.py, beside this file) in place of the C++ foraging controller.
     -->
<scenario name="foraging-python">
  <description>Foot-bot foraging with a simple Python forager (foraging.py beside this file).</description>
  <run seed="1" timestep="0.1" frames-max="5000"/>
  <world plugin="foraging" arena-width="3.9" arena-depth="3.9" wall-thickness="0.1" wall-height="0.5"/>
  <nest region="-1.95 -1.95 -1 1.95"/>
  <food items="15" radius="0.1" region="-0.9 -1.7 1.7 1.7" energy-per-item="1000" energy-per-walking-robot="1"/>
  <light x="-2" y="-1.5" z="1" intensity="3" colour="yellow"/>
  <light x="-2" y="-0.5" z="1" intensity="3" colour="yellow"/>
  <light x="-2" y="0.5" z="1" intensity="3" colour="yellow"/>
  <light x="-2" y="1.5" z="1" intensity="3" colour="yellow"/>
  <agents count="20" size="0.170073516" mass="1.6">
    <controller plugin="python" script="foraging.py" speed="0.1" rest="50"/>
    <place region="-1.95 -1.95 -1 1.95"/>
  </agents>
  <render camera="top" width="1024" height="1024"/>
</scenario>
