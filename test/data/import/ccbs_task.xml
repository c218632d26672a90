<?xml version="1.0" ?>
<root>
    <agent id="0" start_i="0" start_j="0" goal_i="4" goal_j="7"/>
    <agent id="1" start_i="4" start_j="0" goal_i="0" goal_j="7"/>
    <agent id="2" start_i="2" start_j="3" goal_i="2" goal_j="6"/>
</root>
