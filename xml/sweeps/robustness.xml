<?xml version="1.0" encoding="UTF-8"?>
<!-- How completion falls with agent failures: the four block kinds x agent
     failure rates (per agent per simulated minute; a failed agent stops for
     good, as an obstacle, keeping any block it carries) at 12 agents on the
     kinds diamond with 30 free blocks for 24 cells; 20 repetitions = 480 runs.
     A run that can no longer finish ends with completed false and a reason. -->
<sweep name="robustness" scenario="../scenarios/kinds-faults.xml" repetitions="20" base-seed="1"
       database="robustness.sqlite">
  <axis path="structure.plugin" seeds="shared">
    <value>inert</value><value>labelled</value><value>relabelable</value><value>communicating-blocks</value>
  </axis>
  <axis path="faults.agent-failure" seeds="shared">
    <value>0</value><value>0.05</value><value>0.1</value><value>0.2</value><value>0.5</value><value>1</value>
  </axis>
</sweep>
