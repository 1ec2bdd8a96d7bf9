<?xml version="1.0" encoding="UTF-8"?>
<!-- share/doc/fidelity.md, base: the defaults: the 2008 rules (sensing, VFF, placement, slow zone, one-trip targets) and VES's escapes.
     Agents x block-sensor range x 20 runs: the baseline every other sweep
     here is compared with: ves report fidelity-base.sqlite fidelity-NAME.sqlite -->
<sweep name="fidelity-base" scenario="../../scenarios/thesis-testcase.xml" repetitions="20" base-seed="12"
       database="fidelity-base.sqlite">
  <axis path="agents.count"><value>1</value><value>2</value><value>4</value><value>8</value><value>16</value><value>24</value></axis>
  <axis path="agents.sensor[block].range"><value>10</value><value>40</value><value>70</value></axis>
</sweep>
