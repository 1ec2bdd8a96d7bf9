<?xml version="1.0" encoding="UTF-8"?>
<!-- A quick look at the thesis's question: 7 agent counts x 3 block-sensor
     ranges x 5 repetitions = 105 runs (about a minute on two cores). -->
<sweep name="thesis-quick" scenario="../scenarios/thesis-testcase.xml" repetitions="5" base-seed="1"
       database="thesis-quick.sqlite">
  <axis path="agents.count">
    <value>1</value><value>2</value><value>4</value><value>8</value><value>12</value><value>16</value><value>24</value>
  </axis>
  <axis path="agents.sensor[block].range">
    <value>10</value><value>40</value><value>70</value>
  </axis>
</sweep>
