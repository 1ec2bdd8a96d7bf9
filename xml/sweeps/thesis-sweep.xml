<?xml version="1.0" encoding="UTF-8"?>
<!-- The thesis's whole sweep (chapter 4): 24 agent counts x 31 block-sensor
     ranges (10 to 70 ft) x 40 repetitions = 29,760 runs. Every agent gets the
     range of the sweep point (the original set it on the newest agent only). -->
<sweep name="thesis-sweep" scenario="../scenarios/thesis-testcase.xml" repetitions="40" base-seed="1"
       database="thesis-sweep.sqlite">
  <axis path="agents.count" from="1" to="24" step="1"/>
  <axis path="agents.sensor[block].range" from="10" to="70" step="2"/>
</sweep>
