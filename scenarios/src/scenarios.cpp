namespace turf::scenarios {}
