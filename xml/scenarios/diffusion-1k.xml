<?xml version="1.0" encoding="UTF-8"?>
<!-- ARGoS's foot-bot diffusion (argos3-examples diffusion_1000.argos), rebuilt:
     1000 robots in a walled 32 x 32 m arena with 100 static boxes and
     100 static cylinders, everything placed uniformly at random with random
     headings. Units are metres; 10 frames a second, as ARGoS's ticks_per_second.
     Density as diffusion_1000: ~1 robot per m^2, 0.1 boxes and 0.1 cylinders a robot. -->
<scenario name="diffusion-1k">
  <description>Foot-bot diffusion: drive straight, turn away from whatever the proximity ring sees.</description>
  <run seed="1" timestep="0.1" frames-max="1000"/>
  <world plugin="diffusion" arena-width="32" arena-depth="32" boxes="100" box-size="0.3"
         cylinders="100" cylinder-radius="0.15"/>
  <agents count="1000" size="0.17" mass="1.6">
    <controller plugin="diffusion" alpha="7.5" delta="0.1" velocity="0.05"/>
    <sensor label="proximity" plugin="proximity-ring" rays="24" reach="0.1"/>
    <actuator label="wheels" plugin="differential-drive" wheel-base="0.14"/>
  </agents>
  <render camera="top" width="1024" height="1024"/>
</scenario>
