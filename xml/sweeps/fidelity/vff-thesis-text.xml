<?xml version="1.0" encoding="UTF-8"?>
<!-- share/doc/fidelity.md, vff-thesis-text: VFF as the thesis's Eq. 1-3 word it, detectors sweeping every frame: VES before issue 12, with today's escapes.
     Agents x block-sensor range x 20 runs; compare with base.xml:
         ves report fidelity-base.sqlite fidelity-vff-thesis-text.sqlite (with the out option) -->
<sweep name="fidelity-vff-thesis-text" scenario="../../scenarios/thesis-testcase.xml" repetitions="20" base-seed="12"
       database="fidelity-vff-thesis-text.sqlite">
  <axis path="agents.count"><value>1</value><value>2</value><value>4</value><value>8</value><value>16</value><value>24</value></axis>
  <axis path="agents.sensor[block].range"><value>10</value><value>40</value><value>70</value></axis>
  <axis path="agents.avoidance.mode"><value>thesis-text</value></axis>
  <axis path="agents.sensor[block].sense-while"><value>always</value></axis>
  <axis path="agents.sensor[site].sense-while"><value>always</value></axis>
</sweep>
