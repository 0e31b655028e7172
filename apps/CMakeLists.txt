# quad_sim (issue 3)
