# stplan::render — OSMesa rendering (see issue: OSMesa rendering).
