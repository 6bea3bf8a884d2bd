<?xml version="1.0" encoding="UTF-8"?>
<!-- Road types. Lane width 3.5 m: the RL lane change shifts waypoints by exactly one lane.
     sidewalkWidth gives every edge a sidewalk (lane index 0); driving lanes start at index 1. -->
<types>
    <!-- 2 driving lanes per direction, 50 km/h -->
    <type id="arterial" numLanes="2" speed="13.89" width="3.5" sidewalkWidth="3.0" priority="3"/>
    <!-- 1 driving lane per direction, 40 km/h; passing means using the opposite lane -->
    <type id="street" numLanes="1" speed="11.11" width="3.5" sidewalkWidth="2.0" priority="1"/>
</types>
