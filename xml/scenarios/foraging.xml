<?xml version="1.0" encoding="UTF-8"?>
<!-- ARGoS's foraging example (argos3-examples experiments/foraging.argos and
     its loop functions), rebuilt from plugins: a 4 x 4 m arena (walls 0.1 m
     thick, centred on +-2 m), the grey nest west of x = -1 m, 15 food items of
     radius 0.1 m placed uniformly in x -0.9..1.7, y -1.7..1.7 (a new one
     whenever one is dropped in the nest), four yellow lights of intensity 3 at
     the west wall, 1 m up, and 20 foot-bots placed uniformly in the west strip
     with uniform headings. Metres; 10 frames a second; 500 s. -->
<scenario name="foraging">
  <description>Foot-bot foraging: rest in the nest, explore for food, bring it back; energy and food collected.</description>
  <run seed="1" timestep="0.1" frames-max="5000"/>
  <world plugin="foraging" arena-width="3.9" arena-depth="3.9" wall-thickness="0.1" wall-height="0.5"/>
  <nest region="-1.95 -1.95 -1 1.95"/>
  <food items="15" radius="0.1" region="-0.9 -1.7 1.7 1.7" energy-per-item="1000" energy-per-walking-robot="1"/>
  <light x="-2" y="-1.5" z="1" intensity="3" colour="yellow"/>
  <light x="-2" y="-0.5" z="1" intensity="3" colour="yellow"/>
  <light x="-2" y="0.5" z="1" intensity="3" colour="yellow"/>
  <light x="-2" y="1.5" z="1" intensity="3" colour="yellow"/>
  <agents count="20" size="0.170073516" mass="1.6">
    <controller plugin="foraging" go-straight-min="-5" go-straight-max="5" delta="0.1"
                hard-turn-angle="90" soft-turn-angle="70" no-turn-angle="10" max-speed="10"
                rest-to-explore="0.1" explore-to-rest="0.1" food-explore-to-rest="0.01" food-rest-to-explore="0.01"
                collision-explore-to-rest="0.01" social-explore-to-rest="0.01" social-rest-to-explore="0.01"
                minimum-resting-time="50" minimum-unsuccessful-explore-time="600"
                minimum-search-for-place-in-nest-time="50"/>
    <place region="-1.95 -1.95 -1 1.95"/>
  </agents>
  <render camera="top" width="1024" height="1024"/>
</scenario>
