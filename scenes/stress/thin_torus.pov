// STRESS: a thin torus far away: torus { 10, 0.001 } seen from 1000 units.
// The ray/torus quartic has coefficients ~1e12 around a minor radius of
// 1e-3 (r^2 = 1e-6), so solving it at the ray origin loses every digit.
// The camera looks straight down the torus's axis with a very narrow angle
// at the tube where it crosses the +x axis: the tube fills a vertical band
// about a tenth of the image wide.
// EXPECT: a straight band of constant width (same columns hit in every
// row), no holes, no speckles, no hits outside it, no NaN. The band is
// |x - 10| <= 0.001 in world units; at 160 px across 0.02 units that is
// 16 px (8 px at 80).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <10, 1000, 0> look_at <10, 0, 0> sky z right x*4/3 up y angle 0.001146 }
light_source { <10, 2000, -300> color rgb 1 }
background { color rgb <0.1, 0.1, 0.2> }
torus { 10, 0.001 pigment { color rgb <1, 0.8, 0.3> } }
