# The lateral momentum balance of one car in a steady curve on a simulate history
# (structure.coupling = contact or rigid track): over the samples with t1 <= t <= t2,
#   int sum_k H_k dt + M (V^2 kappa cos(phi) - g sin(phi)) T + sum_i m_i (ydot_i(t2) - ydot_i(t1)) = 0,
# H_k the track-shifting force of wheelset k (the lateral forces of its wheels on the rails
# in the track plane, + left), M the car's mass (body mb, two bogies mt, four wheelsets
# mw), y_i the bodies' and wheelsets' lateral displacements relative to the track (body_y,
# bogie<j>_y, ws<k>_y), their rates by central differences over +-dt s.  Prints: mean sum
# H (N), M (V^2 kappa cos phi - g sin phi) (N), the momentum change over T (N), the
# residual and the residual without the momentum term, both relative to the second.
# Usage: awk -v mb= -v mt= -v mw= -v V= -v kap= -v phi= -v t1= -v t2= -v dt= -f contact_balance.awk TSV
BEGIN { FS = "\t" }
/^#/ { next }
!h++ { for (i = 1; i <= NF; i++) k[$i] = i; next }
{ n++; t[n] = $1; H[n] = $k["H1"] + $k["H2"] + $k["H3"] + $k["H4"]
  p[n] = mb * $k["body_y"] + mt * ($k["bogie1_y"] + $k["bogie2_y"]) + \
         mw * ($k["ws1_y"] + $k["ws2_y"] + $k["ws3_y"] + $k["ws4_y"]) }
function rate(i,  a, b) {
  for (a = i; a > 1 && t[a] > t[i] - dt + 1e-9; a--) ; for (b = i; b < n && t[b] < t[i] + dt - 1e-9; b++) ;
  return (p[b] - p[a]) / (t[b] - t[a]) }
END {
  for (i = 1; i <= n; i++) { if (!a && t[i] >= t1 - 1e-9) a = i; if (t[i] <= t2 + 1e-9) b = i }
  I = 0; for (i = a; i < b; i++) I += 0.5 * (H[i] + H[i + 1]) * (t[i + 1] - t[i])
  T = t[b] - t[a]; F = (mb + 2 * mt + 4 * mw) * (V * V * kap * cos(phi) - 9.80665 * sin(phi))
  dp = (rate(b) - rate(a)) / T
  printf "%.6g\t%.6g\t%.6g\t%.6g\t%.6g\n", I / T, F, dp, (I / T + F + dp) / F, (I / T + F) / F
}
