// Placeholder translation unit until the perception stages land.
namespace turf::perception {}
