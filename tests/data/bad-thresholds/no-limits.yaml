# no limits at all
missions: {}
