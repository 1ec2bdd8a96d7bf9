<?xml version="1.0" encoding="UTF-8"?>
<!-- share/doc/fidelity.md, no-escapes: no trap escape and no wander (the 2008 builder had neither); stall escape and give-up stay.
     Agents x block-sensor range x 20 runs; compare with base.xml:
         ves report fidelity-base.sqlite fidelity-no-escapes.sqlite (with the out option) -->
<sweep name="fidelity-no-escapes" scenario="../../scenarios/thesis-testcase.xml" repetitions="20" base-seed="12"
       database="fidelity-no-escapes.sqlite">
  <axis path="agents.count"><value>1</value><value>2</value><value>4</value><value>8</value><value>16</value><value>24</value></axis>
  <axis path="agents.sensor[block].range"><value>10</value><value>40</value><value>70</value></axis>
  <axis path="agents.controller.trap-frames"><value>0</value></axis>
  <axis path="agents.controller.search-frames"><value>0</value></axis>
  <axis path="run.frames-max"><value>100000</value></axis>
</sweep>
