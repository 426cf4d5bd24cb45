# filled in by the shapegen work
