<?xml version="1.0" encoding="UTF-8"?>
<!-- share/doc/fidelity.md, plugin-defaults: the thesis case with the plugins' own
     defaults for the three rules the 2008 code had (VES's defaults until the
     thesis scenarios took the 2008 rules): uniform start positions, the slow
     zone near the site and near free blocks (3 ft), detector targets kept
     across trips. Agents x block-sensor range x 20 runs; compare with base.xml:
         ves report fidelity-base.sqlite fidelity-plugin-defaults.sqlite (with the out option) -->
<sweep name="fidelity-plugin-defaults" scenario="../../scenarios/thesis-testcase.xml" repetitions="20" base-seed="12"
       database="fidelity-plugin-defaults.sqlite">
  <axis path="agents.count"><value>1</value><value>2</value><value>4</value><value>8</value><value>16</value><value>24</value></axis>
  <axis path="agents.sensor[block].range"><value>10</value><value>40</value><value>70</value></axis>
  <axis path="world.placement"><value>uniform</value></axis>
  <axis path="agents.controller.slow-zone"><value>site-and-blocks</value></axis>
  <axis path="agents.controller.slow-radius"><value>3</value></axis>
  <axis path="agents.sensor[block].target-rule"><value>track</value></axis>
  <axis path="agents.sensor[site].target-rule"><value>track</value></axis>
</sweep>
