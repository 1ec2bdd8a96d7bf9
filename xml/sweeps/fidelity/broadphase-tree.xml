<?xml version="1.0" encoding="UTF-8"?>
<!-- share/doc/fidelity.md, broadphase-tree: Bullet's dynamic AABB tree instead of sweep and prune.
     Agents x block-sensor range x 20 runs; compare with base.xml:
         ves report fidelity-base.sqlite fidelity-broadphase-tree.sqlite (with the out option) -->
<sweep name="fidelity-broadphase-tree" scenario="../../scenarios/thesis-testcase.xml" repetitions="20" base-seed="12"
       database="fidelity-broadphase-tree.sqlite">
  <axis path="agents.count"><value>1</value><value>2</value><value>4</value><value>8</value><value>16</value><value>24</value></axis>
  <axis path="agents.sensor[block].range"><value>10</value><value>40</value><value>70</value></axis>
  <axis path="run.broadphase"><value>dynamic-tree</value></axis>
</sweep>
