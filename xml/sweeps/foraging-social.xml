<?xml version="1.0" encoding="UTF-8"?>
<!-- Does listening pay? foraging-social.xml with 2 to 20 social robots beside
     10 solitary ones, 10 repetitions (50 runs); ves report foraging-social.sqlite
     with metric items_delivered and group social (or solitary) compares the groups. -->
<sweep name="foraging-social" scenario="../scenarios/foraging-social.xml" repetitions="10" base-seed="1"
       database="foraging-social.sqlite" run-timeout="600">
  <axis path="agents[social].count"><value>2</value><value>5</value><value>10</value><value>15</value><value>20</value></axis>
</sweep>
