<?xml version="1.0" encoding="UTF-8"?>
<!-- The thesis's range-10 artifact: agents 1..8 x block-sensor range 10..20,
     with ranges assigned as the thesis's own sweep driver did: it stepped the
     range 10 -> 70 for a fixed agent count, then set it back to 10 and added
     one agent, and only that agent got 10. So at range 10, agents 0..N-2 have
     70 ft and only the newest has 10. Compare with thesis-artifact-fixed.xml
     (every agent gets the point's range; the same seeds). 40 runs a point, as the
     thesis says (its driver ran 10), to settle the question firmly:
         ves sweep thesis-artifact.xml && ves sweep thesis-artifact-fixed.xml
         ves report thesis-artifact-fixed.sqlite thesis-artifact.sqlite (with the out option) -->
<sweep name="thesis-artifact" scenario="../scenarios/thesis-testcase.xml" repetitions="40" base-seed="1"
       database="thesis-artifact.sqlite" legacy-range="newest-agent" legacy-kept="70">
  <axis path="agents.count" from="1" to="8" step="1"/>
  <axis path="agents.sensor[block].range" from="10" to="20" step="2"/>
</sweep>
