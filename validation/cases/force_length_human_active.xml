<?xml version="1.0" encoding="UTF-8"?>
<validation_case version="1" title="Active force-length against human single-fibre experiments (report)"
    description="The default active force-length curves of the Millard 2012 and Thelen 2003 families against Gollapudi and Lin (2009)'s human single-fibre measurements. The model curves are not fitted to these data; the RMS difference is reported, not judged.">
  <computation kind="digitized_curve" curve="active_force_length" x_column="x" y_column="fal"
      optimal_sarcomere_length_um="2.7" families="millard2012 thelen2003" subject="Gollapudi and Lin 2009 (human fibres)"/>
  <reference file="../shared/data/published/digitized_muscle_experiments_millard/GollapudiLin2009_Fig7b.csv"
      source="Gollapudi SK, Lin DC (2009) Experimental determination of sarcomere force-length relationship in type-I human skeletal muscle fibers. J Biomech 42(13):2011-2016, Fig 7b; digitised by M. Millard (github.com/mjhmilla/DigitizedMusculotendonData, MIT licence)"
      details="x: sarcomere length in um, normalised here by an optimal sarcomere length of 2.7 um (human fibres); y: active force normalised by its maximum"/>
  <metric kind="rms" mode="report_only" reason="digitised experiments: the model is not meant to fit them exactly"/>
</validation_case>
