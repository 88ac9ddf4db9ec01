namespace turf::world {}
