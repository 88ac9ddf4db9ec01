namespace turf::agents {}
