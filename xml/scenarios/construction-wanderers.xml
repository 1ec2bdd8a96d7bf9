<?xml version="1.0" encoding="UTF-8"?>
<!-- Two control schemes in one world: the thesis's builders, and ARGoS's
     diffusion robots wandering through the arena as moving obstacles. The
     wanderers are round, wheeled (a differential drive of their own besides
     the construction world's holonomic one, which they leave idle) and start
     in the arena's south-west quarter; the builders wherever the world puts
     them. Sweep the wanderers' count with xml/sweeps/wanderers.xml. -->
<scenario name="construction-wanderers">
  <description>Builders finish the diamond while diffusion robots wander through the arena.</description>
  <run seed="1" timestep="0.016666666666666666" frames-max="200000"/>
  <world plugin="construction" arena-width="51" arena-depth="51" wall-height="51" friction="0.5"
         clearance="1.6" spacing="1.1"/>
  <blocks count="24" size="1" mass="1" friction="0.5" restitution="0"/>
  <shape file="diamond-3.shape"/>
  <structure plugin="communicating-blocks" hop-latency="0"/>
  <agents name="builders" count="12" size="1" mass="1">
    <controller plugin="builder" speed="4" follow-speed="2" slow-speed="1"/>
    <avoidance plugin="vff" sensor="obstacle" repulsion="1" wall-follow-angle="145"/>
    <sensor label="hold" plugin="hold" length="1.6"/>
    <sensor label="block" plugin="colour-detector" colour="white" range="70" rate="0.2" step="1.12" sense-while="!hold"/>
    <sensor label="site" plugin="colour-detector" colour="dark-grey" range="36.06" rate="0.2" step="1.12" hold-frames="600"
            sense-while="hold"/>
    <sensor label="obstacle" plugin="sonar-ring" rays="18" range="72.12"/>
    <sensor label="perimeter" plugin="perimeter" length="0.2"/>
  </agents>
  <agents name="wanderers" count="6" size="1" mass="2" shape="cylinder">
    <controller plugin="diffusion" velocity="2"/>
    <sensor label="proximity" plugin="proximity-ring" rays="24" reach="1.5"/>
    <actuator label="wheels" plugin="differential-drive" wheel-base="0.8"/>
    <place region="-24 -24 -2 -2"/>
  </agents>
</scenario>
