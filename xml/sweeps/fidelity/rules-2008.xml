<?xml version="1.0" encoding="UTF-8"?>
<!-- share/doc/fidelity.md, rules-2008: the 2008 start placement, slow zone and one-trip targets (thesis-2008-rules.xml).
     Agents x block-sensor range x 20 runs; compare with base.xml:
         ves report fidelity-base.sqlite fidelity-rules-2008.sqlite (with the out option) -->
<sweep name="fidelity-rules-2008" scenario="../../scenarios/thesis-2008-rules.xml" repetitions="20" base-seed="12"
       database="fidelity-rules-2008.sqlite">
  <axis path="agents.count"><value>1</value><value>2</value><value>4</value><value>8</value><value>16</value><value>24</value></axis>
  <axis path="agents.sensor[block].range"><value>10</value><value>40</value><value>70</value></axis>
</sweep>
