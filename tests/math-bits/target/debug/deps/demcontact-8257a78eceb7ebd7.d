/work/wt/core/tests/math-bits/target/debug/deps/demcontact-8257a78eceb7ebd7.d: /work/wt/core/src/lib.rs /work/wt/core/src/adhesion/mod.rs /work/wt/core/src/adhesion/linear.rs /work/wt/core/src/calibration/mod.rs /work/wt/core/src/calibration/compression.rs /work/wt/core/src/calibration/restitution.rs /work/wt/core/src/calibration/timestep.rs /work/wt/core/src/calibration/voigt.rs /work/wt/core/src/contact.rs /work/wt/core/src/error.rs /work/wt/core/src/geometry.rs /work/wt/core/src/material.rs /work/wt/core/src/normal/mod.rs /work/wt/core/src/normal/hertz.rs /work/wt/core/src/normal/linear.rs /work/wt/core/src/normal/thornton_ning.rs /work/wt/core/src/real.rs /work/wt/core/src/rolling/mod.rs /work/wt/core/src/rolling/constant_torque.rs /work/wt/core/src/rolling/epsd.rs /work/wt/core/src/tangential/mod.rs /work/wt/core/src/tangential/mindlin.rs /work/wt/core/src/tangential/spring.rs /work/wt/core/src/truncated_sphere/mod.rs /work/wt/core/src/truncated_sphere/params.rs /work/wt/core/src/truncated_sphere/particle.rs /work/wt/core/src/truncated_sphere/pressure.rs /work/wt/core/src/truncated_sphere/radius.rs /work/wt/core/src/vector.rs /work/wt/core/src/voronoi/mod.rs /work/wt/core/src/voronoi/cell/mod.rs /work/wt/core/src/voronoi/cell/build.rs /work/wt/core/src/voronoi/cell/candidates.rs /work/wt/core/src/voronoi/cell/clip.rs /work/wt/core/src/voronoi/cell/measure.rs /work/wt/core/src/voronoi/linear.rs

/work/wt/core/tests/math-bits/target/debug/deps/libdemcontact-8257a78eceb7ebd7.rmeta: /work/wt/core/src/lib.rs /work/wt/core/src/adhesion/mod.rs /work/wt/core/src/adhesion/linear.rs /work/wt/core/src/calibration/mod.rs /work/wt/core/src/calibration/compression.rs /work/wt/core/src/calibration/restitution.rs /work/wt/core/src/calibration/timestep.rs /work/wt/core/src/calibration/voigt.rs /work/wt/core/src/contact.rs /work/wt/core/src/error.rs /work/wt/core/src/geometry.rs /work/wt/core/src/material.rs /work/wt/core/src/normal/mod.rs /work/wt/core/src/normal/hertz.rs /work/wt/core/src/normal/linear.rs /work/wt/core/src/normal/thornton_ning.rs /work/wt/core/src/real.rs /work/wt/core/src/rolling/mod.rs /work/wt/core/src/rolling/constant_torque.rs /work/wt/core/src/rolling/epsd.rs /work/wt/core/src/tangential/mod.rs /work/wt/core/src/tangential/mindlin.rs /work/wt/core/src/tangential/spring.rs /work/wt/core/src/truncated_sphere/mod.rs /work/wt/core/src/truncated_sphere/params.rs /work/wt/core/src/truncated_sphere/particle.rs /work/wt/core/src/truncated_sphere/pressure.rs /work/wt/core/src/truncated_sphere/radius.rs /work/wt/core/src/vector.rs /work/wt/core/src/voronoi/mod.rs /work/wt/core/src/voronoi/cell/mod.rs /work/wt/core/src/voronoi/cell/build.rs /work/wt/core/src/voronoi/cell/candidates.rs /work/wt/core/src/voronoi/cell/clip.rs /work/wt/core/src/voronoi/cell/measure.rs /work/wt/core/src/voronoi/linear.rs

/work/wt/core/src/lib.rs:
/work/wt/core/src/adhesion/mod.rs:
/work/wt/core/src/adhesion/linear.rs:
/work/wt/core/src/calibration/mod.rs:
/work/wt/core/src/calibration/compression.rs:
/work/wt/core/src/calibration/restitution.rs:
/work/wt/core/src/calibration/timestep.rs:
/work/wt/core/src/calibration/voigt.rs:
/work/wt/core/src/contact.rs:
/work/wt/core/src/error.rs:
/work/wt/core/src/geometry.rs:
/work/wt/core/src/material.rs:
/work/wt/core/src/normal/mod.rs:
/work/wt/core/src/normal/hertz.rs:
/work/wt/core/src/normal/linear.rs:
/work/wt/core/src/normal/thornton_ning.rs:
/work/wt/core/src/real.rs:
/work/wt/core/src/rolling/mod.rs:
/work/wt/core/src/rolling/constant_torque.rs:
/work/wt/core/src/rolling/epsd.rs:
/work/wt/core/src/tangential/mod.rs:
/work/wt/core/src/tangential/mindlin.rs:
/work/wt/core/src/tangential/spring.rs:
/work/wt/core/src/truncated_sphere/mod.rs:
/work/wt/core/src/truncated_sphere/params.rs:
/work/wt/core/src/truncated_sphere/particle.rs:
/work/wt/core/src/truncated_sphere/pressure.rs:
/work/wt/core/src/truncated_sphere/radius.rs:
/work/wt/core/src/vector.rs:
/work/wt/core/src/voronoi/mod.rs:
/work/wt/core/src/voronoi/cell/mod.rs:
/work/wt/core/src/voronoi/cell/build.rs:
/work/wt/core/src/voronoi/cell/candidates.rs:
/work/wt/core/src/voronoi/cell/clip.rs:
/work/wt/core/src/voronoi/cell/measure.rs:
/work/wt/core/src/voronoi/linear.rs:
