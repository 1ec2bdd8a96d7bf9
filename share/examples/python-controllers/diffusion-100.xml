<?xml version="1.0" encoding="UTF-8"?>
<!-- xml/scenarios/diffusion-100.xml with its controller written in Python
     (diffusion.py, beside this file): the same robots, sensors and wheels. -->
<scenario name="diffusion-100-python">
  <description>Foot-bot diffusion, controlled from Python one call a frame for all 100 robots.</description>
  <run seed="1" timestep="0.1" frames-max="1000"/>
  <world plugin="diffusion" arena-width="10.119" arena-depth="10.119" boxes="10" box-size="0.3"
         cylinders="10" cylinder-radius="0.15"/>
  <agents count="100" size="0.17" mass="1.6">
    <controller plugin="python" script="diffusion.py" class="Diffusion" alpha="7.5" delta="0.1" velocity="0.05"/>
    <sensor label="proximity" plugin="proximity-ring" rays="24" reach="0.1"/>
    <actuator label="wheels" plugin="differential-drive" wheel-base="0.14"/>
  </agents>
  <render camera="top" width="1024" height="1024"/>
</scenario>
