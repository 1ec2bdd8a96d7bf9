<?xml version="1.0" encoding="UTF-8"?>
<!-- share/doc/fidelity.md, hop-latency-10: Communicating Blocks with 10 frames a hop for each message between neighbours.
     Agents x block-sensor range x 20 runs; compare with base.xml:
         ves report fidelity-base.sqlite fidelity-hop-latency-10.sqlite (with the out option) -->
<sweep name="fidelity-hop-latency-10" scenario="../../scenarios/thesis-testcase.xml" repetitions="20" base-seed="12"
       database="fidelity-hop-latency-10.sqlite">
  <axis path="agents.count"><value>1</value><value>2</value><value>4</value><value>8</value><value>16</value><value>24</value></axis>
  <axis path="agents.sensor[block].range"><value>10</value><value>40</value><value>70</value></axis>
  <axis path="structure.hop-latency"><value>10</value></axis>
</sweep>
