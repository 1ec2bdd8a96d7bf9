<?xml version="1.0" encoding="UTF-8"?>
<!-- ARGoS's foraging example (foraging.xml): how much food do 5 to 40 robots
     bring to the nest in 500 s? 8 swarm sizes x 10 repetitions = 80 runs. -->
<sweep name="foraging" scenario="../scenarios/foraging.xml" repetitions="10" base-seed="1"
       database="foraging.sqlite" run-timeout="600">
  <axis path="agents.count"><value>5</value><value>10</value><value>15</value><value>20</value>
    <value>25</value><value>30</value><value>35</value><value>40</value></axis>
</sweep>
