<?xml version="1.0" encoding="UTF-8"?>
<!-- share/doc/fidelity.md, sense-always: the 2008 VFF, but both detectors sweep every frame.
     Agents x block-sensor range x 20 runs; compare with base.xml:
         ves report fidelity-base.sqlite fidelity-sense-always.sqlite (with the out option) -->
<sweep name="fidelity-sense-always" scenario="../../scenarios/thesis-testcase.xml" repetitions="20" base-seed="12"
       database="fidelity-sense-always.sqlite">
  <axis path="agents.count"><value>1</value><value>2</value><value>4</value><value>8</value><value>16</value><value>24</value></axis>
  <axis path="agents.sensor[block].range"><value>10</value><value>40</value><value>70</value></axis>
  <axis path="agents.sensor[block].sense-while"><value>always</value></axis>
  <axis path="agents.sensor[site].sense-while"><value>always</value></axis>
</sweep>
