# stplan::sim — Box2D replay (see issue: Box2D replay validator).
