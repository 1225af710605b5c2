# filled by the simulator issue
