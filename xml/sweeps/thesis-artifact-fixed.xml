<?xml version="1.0" encoding="UTF-8"?>
<!-- The thesis's range-10 artifact, fixed: agents 1..8 x block-sensor range
     10..20 with every agent given the point's range (as every VES sweep does).
     The counterpart of thesis-artifact.xml, with the same seeds, so the two
     differ only in the range-10 column's older agents:
         ves report thesis-artifact-fixed.sqlite thesis-artifact.sqlite (with the out option) -->
<sweep name="thesis-artifact-fixed" scenario="../scenarios/thesis-testcase.xml" repetitions="40" base-seed="1"
       database="thesis-artifact-fixed.sqlite">
  <axis path="agents.count" from="1" to="8" step="1"/>
  <axis path="agents.sensor[block].range" from="10" to="20" step="2"/>
</sweep>
