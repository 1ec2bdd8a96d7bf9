<scenario name="x">
  <run seed="1"/>
  <world plugin="construction"/>
  <blocks count="24"/>
  <shape file="diamond-3.shape"/>
  <structure plugin="communicating-blocks"/>
  <agents count="2">
    <controller plugin="builder"/>
    <avoidance plugin="vff"/>
    <sensor label="obstacle" plugin="lidar"/>
  </agents>
</scenario>
