<?xml version="1.0" encoding="UTF-8"?>
<scenario name="seed-outside">
  <run seed="1" frames-max="5000"/>
  <world plugin="construction"/>
  <blocks count="20"/>
  <shape seed="3,0"><row>###.</row><row>####</row></shape>
  <structure plugin="communicating-blocks"/>
  <agents count="2">
    <controller plugin="builder"/>
    <avoidance plugin="vff"/>
    <sensor label="hold" plugin="hold"/>
    <sensor label="block" plugin="colour-detector" colour="white" range="70"/>
    <sensor label="site" plugin="colour-detector" colour="dark-grey" range="36"/>
    <sensor label="obstacle" plugin="sonar-ring"/>
    <sensor label="perimeter" plugin="perimeter"/>
  </agents>
</scenario>
