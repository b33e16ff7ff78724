<?xml version="1.0" encoding="UTF-8"?>
<validation_case version="1" title="Task servo: the closed-loop hand error follows e'' + K_v e' + K_x e = 0"
    description="The planar arm (data/models/planar_arm.xml) under the scenario controller with ideal joint torques computed continuously inside the right-hand side: hand station task on x y, K_x = 100 1/s^2, K_v = 20 1/s (critically damped, omega = 10 rad/s), the target stepped at t = 0 from the resting hand to (0.172, 0.5399) m, joint-centering posture in the null space, CVODE at rtol = atol = 1e-10 for 1.5 s. With the exact model the controller's f = Lambda f* + mu + p makes the task obey e'' + K_v e' + K_x e = 0, so from rest e(t) = e0 (1 + 10 t) exp(-10 t); the simulated hand x and y are compared with it over time.">
  <computation kind="task_error_response" model="data/models/planar_arm.xml" station="hand" axes="0 1"
      kx="100" kv="20" target="0.172 0.5399" posture="joint_centering" end_time="1.5" relative_tolerance="1e-10"
      output_rate="100"/>
  <reference label="closed form" source="closed form of the decoupled task servo: De Sapio et al. (2005) Eq 30 and 38 (f* = x_d'' - K_v e' - K_x e) with f = Lambda f* + mu + p (Eq 31) and the exact model (ideal torques, same Lambda, mu, p as the plant), which gives e'' + K_v e' + K_x e = 0 per task coordinate; critically damped from rest: e(t) = e0 (1 + omega t) exp(-omega t), omega = sqrt(K_x)"/>
  <metric kind="max_abs" tolerance="1e-5"
      reason="m, over hand x, hand y and their joint deviation: the closed loop is exact, so what remains is CVODE's integration error at rtol = atol = 1e-10 (observed 4.3e-10 m against an initial error of 81 mm; the same kind at K_v = 19 and 30, under- and over-damped, gives 3.6e-10 and 2.5e-10 m); 1e-5 m leaves five decades for other platforms and step histories and is still ~1e-4 of the move, so a wrong Lambda, mu, p, a posture torque leaking into the task (Eq 27) or a gain applied wrongly fails"/>
</validation_case>
