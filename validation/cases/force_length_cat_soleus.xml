<?xml version="1.0" encoding="UTF-8"?>
<validation_case version="1" title="Active force-length against cat soleus experiments (report)"
    description="The default active force-length curves of the Millard 2012 and Thelen 2003 families against Brown, Scott and Loeb (1996)'s whole cat soleus measurements around optimal length. Report only: the RMS is shown, not judged.">
  <computation kind="digitized_curve" curve="active_force_length" x_column="x" y_column="fl"
      families="millard2012 thelen2003" subject="Brown, Scott, Loeb 1996 (cat soleus)"/>
  <reference file="../shared/data/published/digitized_muscle_experiments_millard/fig_BrownScottLoeb1996_fig7.csv"
      source="Brown IE, Scott SH, Loeb GE (1996) Mechanics of feline soleus: II. Design and validation of a mathematical model. J Muscle Res Cell Motil 17:221-233, Fig 7; digitised by M. Millard (github.com/mjhmilla/DigitizedMusculotendonData, MIT licence)"
      details="x: fascicle length normalised by optimal length L0; y: force normalised by its maximum"/>
  <metric kind="rms" mode="report_only" reason="digitised experiments: the model is not meant to fit them exactly"/>
</validation_case>
