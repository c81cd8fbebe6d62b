tests/test_coupled: tests/test_coupled.c tests/testutil.h \
 src/lib/core/ld_error.h src/lib/track/ld_hunting.h \
 src/lib/core/ld_params.h src/lib/integrate/ld_integ2.h \
 src/lib/structure/ld_structure.h src/lib/integrate/ld_band.h \
 src/lib/coupled/ld_tt.h src/lib/vehicle/ld_train.h \
 src/lib/vehicle/ld_vehicle.h src/lib/track/ld_irreg.h \
 src/lib/track/ld_track.h src/lib/contact/ld_wrgeom.h \
 src/lib/vehicle/ld_vehicle.h src/lib/coupled/ld_tt_impl.h \
 src/lib/track/ld_virreg.h src/lib/coupled/ld_tt.h
tests/testutil.h:
src/lib/core/ld_error.h:
src/lib/track/ld_hunting.h:
src/lib/core/ld_params.h:
src/lib/integrate/ld_integ2.h:
src/lib/structure/ld_structure.h:
src/lib/integrate/ld_band.h:
src/lib/coupled/ld_tt.h:
src/lib/vehicle/ld_train.h:
src/lib/vehicle/ld_vehicle.h:
src/lib/track/ld_irreg.h:
src/lib/track/ld_track.h:
src/lib/contact/ld_wrgeom.h:
src/lib/vehicle/ld_vehicle.h:
src/lib/coupled/ld_tt_impl.h:
src/lib/track/ld_virreg.h:
src/lib/coupled/ld_tt.h:
