# filled by the lost-sim issue
