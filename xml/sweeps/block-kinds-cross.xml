<?xml version="1.0" encoding="UTF-8"?>
<!-- Werfel's four block kinds on cross-41 (seed at the west end of its middle row, as
     inert blocks need): 4 kinds x 7 agent counts x 20 repetitions = 560 runs.
     Seeds are shared across kinds (seeds="shared"), so each kind
     meets the same placements. ves report draws time against agents per kind. -->
<sweep name="block-kinds-cross" scenario="../scenarios/kinds-cross.xml" repetitions="20" base-seed="1"
       database="block-kinds-cross.sqlite">
  <axis path="structure.plugin" seeds="shared">
    <value>inert</value><value>labelled</value><value>relabelable</value><value>communicating-blocks</value>
  </axis>
  <axis path="agents.count">
    <value>1</value><value>2</value><value>4</value><value>8</value><value>12</value><value>16</value><value>24</value>
  </axis>
</sweep>
