<!-- Extra metabolics probes for validation/reference/generate_osim_metabolics.py and
     tests/metabolics: inserted into the ProbeSet of Gait10dof18musc/subject01_metabolics.osim
     (beside its own Umberger2010 probe "metabolics") to exercise the options. -->
<Umberger2010MuscleMetabolicsProbe name="umberger_options">
  <basal_rate_on>true</basal_rate_on>
  <aerobic_factor>1.2</aerobic_factor>
  <basal_coefficient>1.1</basal_coefficient>
  <basal_exponent>0.9</basal_exponent>
  <muscle_effort_scaling_factor>0.8</muscle_effort_scaling_factor>
  <use_Bhargava_recruitment_model>false</use_Bhargava_recruitment_model>
  <include_negative_mechanical_work>false</include_negative_mechanical_work>
  <forbid_negative_total_power>false</forbid_negative_total_power>
  <report_total_metabolics_only>false</report_total_metabolics_only>
  <gain>1.5</gain>
  <Umberger2010MuscleMetabolicsProbe_MetabolicMuscleParameterSet><objects>
    <Umberger2010MuscleMetabolicsProbe_MetabolicMuscleParameter name="hamstrings_r"><ratio_slow_twitch_fibers>0.49</ratio_slow_twitch_fibers></Umberger2010MuscleMetabolicsProbe_MetabolicMuscleParameter>
    <Umberger2010MuscleMetabolicsProbe_MetabolicMuscleParameter name="bifemsh_r"><ratio_slow_twitch_fibers>0.53</ratio_slow_twitch_fibers></Umberger2010MuscleMetabolicsProbe_MetabolicMuscleParameter>
    <Umberger2010MuscleMetabolicsProbe_MetabolicMuscleParameter name="glut_max_r"><ratio_slow_twitch_fibers>0.55</ratio_slow_twitch_fibers></Umberger2010MuscleMetabolicsProbe_MetabolicMuscleParameter>
    <Umberger2010MuscleMetabolicsProbe_MetabolicMuscleParameter name="iliopsoas_r"><ratio_slow_twitch_fibers>0.5</ratio_slow_twitch_fibers><use_provided_muscle_mass>true</use_provided_muscle_mass><provided_muscle_mass>0.9</provided_muscle_mass></Umberger2010MuscleMetabolicsProbe_MetabolicMuscleParameter>
    <Umberger2010MuscleMetabolicsProbe_MetabolicMuscleParameter name="rect_fem_r"><ratio_slow_twitch_fibers>0.39</ratio_slow_twitch_fibers></Umberger2010MuscleMetabolicsProbe_MetabolicMuscleParameter>
    <Umberger2010MuscleMetabolicsProbe_MetabolicMuscleParameter name="vasti_r"><ratio_slow_twitch_fibers>0.5</ratio_slow_twitch_fibers><specific_tension>600000</specific_tension><density>1100</density></Umberger2010MuscleMetabolicsProbe_MetabolicMuscleParameter>
    <Umberger2010MuscleMetabolicsProbe_MetabolicMuscleParameter name="gastroc_r"><ratio_slow_twitch_fibers>0.54</ratio_slow_twitch_fibers></Umberger2010MuscleMetabolicsProbe_MetabolicMuscleParameter>
    <Umberger2010MuscleMetabolicsProbe_MetabolicMuscleParameter name="soleus_r"><ratio_slow_twitch_fibers>0.8</ratio_slow_twitch_fibers></Umberger2010MuscleMetabolicsProbe_MetabolicMuscleParameter>
    <Umberger2010MuscleMetabolicsProbe_MetabolicMuscleParameter name="tib_ant_r"><ratio_slow_twitch_fibers>0.7</ratio_slow_twitch_fibers></Umberger2010MuscleMetabolicsProbe_MetabolicMuscleParameter>
    <Umberger2010MuscleMetabolicsProbe_MetabolicMuscleParameter name="hamstrings_l"><ratio_slow_twitch_fibers>0.49</ratio_slow_twitch_fibers></Umberger2010MuscleMetabolicsProbe_MetabolicMuscleParameter>
    <Umberger2010MuscleMetabolicsProbe_MetabolicMuscleParameter name="bifemsh_l"><ratio_slow_twitch_fibers>0.53</ratio_slow_twitch_fibers></Umberger2010MuscleMetabolicsProbe_MetabolicMuscleParameter>
    <Umberger2010MuscleMetabolicsProbe_MetabolicMuscleParameter name="glut_max_l"><ratio_slow_twitch_fibers>0.55</ratio_slow_twitch_fibers></Umberger2010MuscleMetabolicsProbe_MetabolicMuscleParameter>
    <Umberger2010MuscleMetabolicsProbe_MetabolicMuscleParameter name="iliopsoas_l"><ratio_slow_twitch_fibers>0.5</ratio_slow_twitch_fibers></Umberger2010MuscleMetabolicsProbe_MetabolicMuscleParameter>
    <Umberger2010MuscleMetabolicsProbe_MetabolicMuscleParameter name="rect_fem_l"><ratio_slow_twitch_fibers>0.39</ratio_slow_twitch_fibers></Umberger2010MuscleMetabolicsProbe_MetabolicMuscleParameter>
    <Umberger2010MuscleMetabolicsProbe_MetabolicMuscleParameter name="vasti_l"><ratio_slow_twitch_fibers>0.5</ratio_slow_twitch_fibers></Umberger2010MuscleMetabolicsProbe_MetabolicMuscleParameter>
    <Umberger2010MuscleMetabolicsProbe_MetabolicMuscleParameter name="gastroc_l"><ratio_slow_twitch_fibers>0.54</ratio_slow_twitch_fibers></Umberger2010MuscleMetabolicsProbe_MetabolicMuscleParameter>
    <Umberger2010MuscleMetabolicsProbe_MetabolicMuscleParameter name="soleus_l"><ratio_slow_twitch_fibers>0.8</ratio_slow_twitch_fibers></Umberger2010MuscleMetabolicsProbe_MetabolicMuscleParameter>
    <Umberger2010MuscleMetabolicsProbe_MetabolicMuscleParameter name="tib_ant_l"><ratio_slow_twitch_fibers>0.7</ratio_slow_twitch_fibers></Umberger2010MuscleMetabolicsProbe_MetabolicMuscleParameter>
  </objects></Umberger2010MuscleMetabolicsProbe_MetabolicMuscleParameterSet>
</Umberger2010MuscleMetabolicsProbe>
<Bhargava2004MuscleMetabolicsProbe name="bhargava">
  <report_total_metabolics_only>false</report_total_metabolics_only>
  <Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameterSet><objects>
    <Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter name="hamstrings_r"><ratio_slow_twitch_fibers>0.49</ratio_slow_twitch_fibers></Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter>
    <Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter name="bifemsh_r"><ratio_slow_twitch_fibers>0.53</ratio_slow_twitch_fibers></Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter>
    <Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter name="glut_max_r"><ratio_slow_twitch_fibers>0.55</ratio_slow_twitch_fibers></Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter>
    <Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter name="iliopsoas_r"><ratio_slow_twitch_fibers>0.5</ratio_slow_twitch_fibers></Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter>
    <Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter name="rect_fem_r"><ratio_slow_twitch_fibers>0.39</ratio_slow_twitch_fibers></Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter>
    <Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter name="vasti_r"><ratio_slow_twitch_fibers>0.5</ratio_slow_twitch_fibers></Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter>
    <Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter name="gastroc_r"><ratio_slow_twitch_fibers>0.54</ratio_slow_twitch_fibers></Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter>
    <Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter name="soleus_r"><ratio_slow_twitch_fibers>0.8</ratio_slow_twitch_fibers></Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter>
    <Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter name="tib_ant_r"><ratio_slow_twitch_fibers>0.7</ratio_slow_twitch_fibers></Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter>
    <Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter name="hamstrings_l"><ratio_slow_twitch_fibers>0.49</ratio_slow_twitch_fibers></Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter>
    <Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter name="bifemsh_l"><ratio_slow_twitch_fibers>0.53</ratio_slow_twitch_fibers></Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter>
    <Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter name="glut_max_l"><ratio_slow_twitch_fibers>0.55</ratio_slow_twitch_fibers></Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter>
    <Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter name="iliopsoas_l"><ratio_slow_twitch_fibers>0.5</ratio_slow_twitch_fibers></Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter>
    <Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter name="rect_fem_l"><ratio_slow_twitch_fibers>0.39</ratio_slow_twitch_fibers></Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter>
    <Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter name="vasti_l"><ratio_slow_twitch_fibers>0.5</ratio_slow_twitch_fibers></Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter>
    <Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter name="gastroc_l"><ratio_slow_twitch_fibers>0.54</ratio_slow_twitch_fibers></Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter>
    <Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter name="soleus_l"><ratio_slow_twitch_fibers>0.8</ratio_slow_twitch_fibers></Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter>
    <Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter name="tib_ant_l"><ratio_slow_twitch_fibers>0.7</ratio_slow_twitch_fibers></Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter>
  </objects></Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameterSet>
</Bhargava2004MuscleMetabolicsProbe>
<Bhargava2004MuscleMetabolicsProbe name="bhargava_options">
  <basal_rate_on>false</basal_rate_on>
  <use_force_dependent_shortening_prop_constant>true</use_force_dependent_shortening_prop_constant>
  <enforce_minimum_heat_rate_per_muscle>false</enforce_minimum_heat_rate_per_muscle>
  <include_negative_mechanical_work>false</include_negative_mechanical_work>
  <forbid_negative_total_power>false</forbid_negative_total_power>
  <muscle_effort_scaling_factor>1.1</muscle_effort_scaling_factor>
  <report_total_metabolics_only>false</report_total_metabolics_only>
  <normalized_fiber_length_dependence_on_maintenance_rate><PiecewiseLinearFunction><x>0.2 0.6 1 1.4 1.9</x><y>0.3 0.6 1 0.4 0.1</y></PiecewiseLinearFunction></normalized_fiber_length_dependence_on_maintenance_rate>
  <Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameterSet><objects>
    <Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter name="hamstrings_r"><ratio_slow_twitch_fibers>0.49</ratio_slow_twitch_fibers><activation_constant_slow_twitch>35</activation_constant_slow_twitch><activation_constant_fast_twitch>120</activation_constant_fast_twitch><maintenance_constant_slow_twitch>70</maintenance_constant_slow_twitch><maintenance_constant_fast_twitch>100</maintenance_constant_fast_twitch></Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter>
    <Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter name="bifemsh_r"><ratio_slow_twitch_fibers>0.53</ratio_slow_twitch_fibers></Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter>
    <Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter name="glut_max_r"><ratio_slow_twitch_fibers>0.55</ratio_slow_twitch_fibers></Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter>
    <Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter name="iliopsoas_r"><ratio_slow_twitch_fibers>0.5</ratio_slow_twitch_fibers><activation_constant_slow_twitch>35</activation_constant_slow_twitch><activation_constant_fast_twitch>120</activation_constant_fast_twitch><maintenance_constant_slow_twitch>70</maintenance_constant_slow_twitch><maintenance_constant_fast_twitch>100</maintenance_constant_fast_twitch></Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter>
    <Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter name="rect_fem_r"><ratio_slow_twitch_fibers>0.39</ratio_slow_twitch_fibers></Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter>
    <Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter name="vasti_r"><ratio_slow_twitch_fibers>0.5</ratio_slow_twitch_fibers></Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter>
    <Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter name="gastroc_r"><ratio_slow_twitch_fibers>0.54</ratio_slow_twitch_fibers><activation_constant_slow_twitch>35</activation_constant_slow_twitch><activation_constant_fast_twitch>120</activation_constant_fast_twitch><maintenance_constant_slow_twitch>70</maintenance_constant_slow_twitch><maintenance_constant_fast_twitch>100</maintenance_constant_fast_twitch></Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter>
    <Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter name="soleus_r"><ratio_slow_twitch_fibers>0.8</ratio_slow_twitch_fibers><use_provided_muscle_mass>true</use_provided_muscle_mass><provided_muscle_mass>1.3</provided_muscle_mass></Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter>
    <Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter name="tib_ant_r"><ratio_slow_twitch_fibers>0.7</ratio_slow_twitch_fibers></Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter>
    <Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter name="hamstrings_l"><ratio_slow_twitch_fibers>0.49</ratio_slow_twitch_fibers><activation_constant_slow_twitch>35</activation_constant_slow_twitch><activation_constant_fast_twitch>120</activation_constant_fast_twitch><maintenance_constant_slow_twitch>70</maintenance_constant_slow_twitch><maintenance_constant_fast_twitch>100</maintenance_constant_fast_twitch></Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter>
    <Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter name="bifemsh_l"><ratio_slow_twitch_fibers>0.53</ratio_slow_twitch_fibers></Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter>
    <Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter name="glut_max_l"><ratio_slow_twitch_fibers>0.55</ratio_slow_twitch_fibers></Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter>
    <Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter name="iliopsoas_l"><ratio_slow_twitch_fibers>0.5</ratio_slow_twitch_fibers><activation_constant_slow_twitch>35</activation_constant_slow_twitch><activation_constant_fast_twitch>120</activation_constant_fast_twitch><maintenance_constant_slow_twitch>70</maintenance_constant_slow_twitch><maintenance_constant_fast_twitch>100</maintenance_constant_fast_twitch></Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter>
    <Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter name="rect_fem_l"><ratio_slow_twitch_fibers>0.39</ratio_slow_twitch_fibers></Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter>
    <Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter name="vasti_l"><ratio_slow_twitch_fibers>0.5</ratio_slow_twitch_fibers></Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter>
    <Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter name="gastroc_l"><ratio_slow_twitch_fibers>0.54</ratio_slow_twitch_fibers><activation_constant_slow_twitch>35</activation_constant_slow_twitch><activation_constant_fast_twitch>120</activation_constant_fast_twitch><maintenance_constant_slow_twitch>70</maintenance_constant_slow_twitch><maintenance_constant_fast_twitch>100</maintenance_constant_fast_twitch></Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter>
    <Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter name="soleus_l"><ratio_slow_twitch_fibers>0.8</ratio_slow_twitch_fibers></Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter>
    <Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter name="tib_ant_l"><ratio_slow_twitch_fibers>0.7</ratio_slow_twitch_fibers></Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameter>
  </objects></Bhargava2004MuscleMetabolicsProbe_MetabolicMuscleParameterSet>
</Bhargava2004MuscleMetabolicsProbe>
