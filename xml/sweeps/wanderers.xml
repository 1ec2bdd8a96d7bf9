<?xml version="1.0" encoding="UTF-8"?>
<!-- How much do moving obstacles slow the builders? The wanderers' count
     {0..} is not allowed (a group has at least one agent), so 1 to 12, x 10
     repetitions = 50 runs. -->
<sweep name="wanderers" scenario="../scenarios/construction-wanderers.xml" repetitions="10" base-seed="1"
       database="wanderers.sqlite" run-timeout="600">
  <axis path="agents[wanderers].count"><value>1</value><value>3</value><value>6</value><value>9</value><value>12</value></axis>
</sweep>
