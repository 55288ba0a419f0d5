format: tauguard-identification-1
robot: lwr4
sources: [build/results/validate-identification/lwr-train.csv]
torque: sensor
fit:
  method: relative_weight_elimination
  equations: 774183
  iterations: 3
  t_threshold: 145
  weight_threshold_percent: 0.5
  residual_sigma: 0.0071360098356347641
  r_squared: 0.99999956016971858
  condition_number: 3.5498047867210216
  confidence_sigmas: 3
base_parameters:
  - name: ZZ1R
    value: 0.012613205569550335
    standard_error: 7.8258893457483421e-05
    bound: 0.00023477668037245026
    significant: true
  - name: XX2R
    value: 1.1390215636510048
    standard_error: 0.00010048681513490304
    bound: 0.00030146044540470913
    significant: true
  - name: XY2
    value: 0
    standard_error: 0
    bound: 0.00029971480409026038
    significant: false
  - name: XZ2
    value: 0
    standard_error: 0
    bound: 0.00023776598909150024
    significant: false
  - name: YZ2
    value: 0
    standard_error: 0
    bound: 0.0083611580136442164
    significant: false
  - name: ZZ2R
    value: 1.143611289540041
    standard_error: 9.8207969443011385e-05
    bound: 0.00029462390832903415
    significant: true
  - name: MX2
    value: 0
    standard_error: 0
    bound: 2.8647351991266248e-05
    significant: false
  - name: MY2R
    value: 3.0852414167066988
    standard_error: 4.4950312640547591e-06
    bound: 1.3485093792164277e-05
    significant: true
  - name: XX3R
    value: 0.008156604057906516
    standard_error: 6.9646265257307429e-05
    bound: 0.0002089387957719223
    significant: true
  - name: XY3
    value: 0
    standard_error: 0
    bound: 0.0001687753896486644
    significant: false
  - name: XZ3
    value: 0
    standard_error: 0
    bound: 0.00014306846353847122
    significant: false
  - name: YZ3
    value: -0.0071699062611787412
    standard_error: 3.1041566334679229e-05
    bound: 9.3124699004037688e-05
    significant: true
  - name: ZZ3R
    value: 0.012475751620917236
    standard_error: 4.1128632162320995e-05
    bound: 0.00012338589648696298
    significant: true
  - name: MX3
    value: 0
    standard_error: 0
    bound: 2.2535210024223511e-05
    significant: false
  - name: MY3R
    value: 0.021702266107054155
    standard_error: 3.3936645327230505e-06
    bound: 1.0180993598169152e-05
    significant: true
  - name: IA3
    value: 0
    standard_error: 0
    bound: 0.00040242211224349514
    significant: false
  - name: XX4R
    value: 0.40173299201256824
    standard_error: 3.7460585240475863e-05
    bound: 0.0001123817557214276
    significant: true
  - name: XY4
    value: 0
    standard_error: 0
    bound: 6.0991453943663833e-05
    significant: false
  - name: XZ4
    value: 0
    standard_error: 0
    bound: 0.00010298373721386936
    significant: false
  - name: YZ4
    value: 0.0078442058983675504
    standard_error: 2.393998596352198e-05
    bound: 7.1819957890565937e-05
    significant: true
  - name: ZZ4R
    value: 0.40642875493282127
    standard_error: 3.4592942156769292e-05
    bound: 0.00010377882647030788
    significant: true
  - name: MX4
    value: 0
    standard_error: 0
    bound: 1.3362901549454938e-05
    significant: false
  - name: MY4R
    value: -1.2387683810916685
    standard_error: 3.2538426448484307e-06
    bound: 9.7615279345452931e-06
    significant: true
  - name: IA4
    value: 0
    standard_error: 0
    bound: 0.00034004974626197554
    significant: false
  - name: XX5R
    value: 0
    standard_error: 0
    bound: 0.004892329902790744
    significant: false
  - name: XY5
    value: 0
    standard_error: 0
    bound: 8.0102593229945459e-05
    significant: false
  - name: XZ5
    value: 0
    standard_error: 0
    bound: 5.0447589098943651e-05
    significant: false
  - name: YZ5
    value: 0.0064726272362535288
    standard_error: 1.3108763134147614e-05
    bound: 3.9326289402442843e-05
    significant: true
  - name: ZZ5R
    value: 0.0075083710005298147
    standard_error: 2.1549276351300618e-05
    bound: 6.4647829053901857e-05
    significant: true
  - name: MX5
    value: 0
    standard_error: 0
    bound: 9.3291463844389179e-06
    significant: false
  - name: MY5R
    value: 0.026525845036591045
    standard_error: 2.2783302235699578e-06
    bound: 6.8349906707098738e-06
    significant: true
  - name: IA5
    value: 0
    standard_error: 0
    bound: 0.00020069847000586354
    significant: false
  - name: XX6R
    value: 0
    standard_error: 0
    bound: 0.00017003930134889509
    significant: false
  - name: XY6
    value: 0
    standard_error: 0
    bound: 4.1522855098758131e-05
    significant: false
  - name: XZ6
    value: 0
    standard_error: 0
    bound: 5.5513279221840224e-05
    significant: false
  - name: YZ6
    value: 0
    standard_error: 0
    bound: 4.8023407389510592e-05
    significant: false
  - name: ZZ6R
    value: 0
    standard_error: 0
    bound: 0.0037399044382356804
    significant: false
  - name: MX6
    value: 0
    standard_error: 0
    bound: 8.3015275517361408e-06
    significant: false
  - name: MY6R
    value: 0.0024078452202719028
    standard_error: 2.2909493441157901e-06
    bound: 6.8728480323473702e-06
    significant: true
  - name: IA6
    value: 0
    standard_error: 0
    bound: 0.00032814959145787011
    significant: false
  - name: XX7R
    value: 0
    standard_error: 0
    bound: 8.5127525013182831e-05
    significant: false
  - name: XY7
    value: 0
    standard_error: 0
    bound: 3.8779689208422181e-05
    significant: false
  - name: XZ7
    value: 0
    standard_error: 0
    bound: 3.6460416884739423e-05
    significant: false
  - name: YZ7
    value: 0
    standard_error: 0
    bound: 3.9602013007899612e-05
    significant: false
  - name: ZZ7
    value: 0
    standard_error: 0
    bound: 5.810757119262421e-05
    significant: false
  - name: MX7
    value: 0
    standard_error: 0
    bound: 8.3799868239607636e-06
    significant: false
  - name: MY7
    value: 0
    standard_error: 0
    bound: 1.1671777127006566e-05
    significant: false
  - name: IA7
    value: 0
    standard_error: 0
    bound: 0.0001769981208055395
    significant: false
friction:
  - joint: 1
    coulomb_positive:
      value: 1.0662224554393698
      standard_error: 2.9308572912501282e-05
      bound: 8.7925718737503849e-05
      significant: true
    coulomb_negative:
      value: -0.86630356767888195
      standard_error: 2.8718728902602608e-05
      bound: 8.6156186707807817e-05
      significant: true
    viscous:
      value: 0
      standard_error: 0
      bound: 0.00052029048185421405
      significant: false
  - joint: 2
    coulomb_positive:
      value: 0.55948442814597377
      standard_error: 3.046936170866796e-05
      bound: 9.1408085126003878e-05
      significant: true
    coulomb_negative:
      value: -0.35975231541662983
      standard_error: 3.1681223227641352e-05
      bound: 9.5043669682924056e-05
      significant: true
    viscous:
      value: 0
      standard_error: 0
      bound: 0.013155390074375646
      significant: false
  - joint: 3
    coulomb_positive:
      value: 1.0953005302201988
      standard_error: 2.9401735326839564e-05
      bound: 8.8205205980518693e-05
      significant: true
    coulomb_negative:
      value: -0.89529725426609963
      standard_error: 2.9602338850499111e-05
      bound: 8.8807016551497334e-05
      significant: true
    viscous:
      value: 0
      standard_error: 0
      bound: 0.00054642752869848142
      significant: false
  - joint: 4
    coulomb_positive:
      value: 0.91402323278154674
      standard_error: 3.1241025073091323e-05
      bound: 9.3723075219273962e-05
      significant: true
    coulomb_negative:
      value: -0.71410728523297307
      standard_error: 3.1356371221864333e-05
      bound: 9.4069113665593007e-05
      significant: true
    viscous:
      value: 0
      standard_error: 0
      bound: 0.0018507907173666181
      significant: false
  - joint: 5
    coulomb_positive:
      value: 0.3805194618646463
      standard_error: 3.0170857931501406e-05
      bound: 9.051257379450421e-05
      significant: true
    coulomb_negative:
      value: -0.18046793202096992
      standard_error: 3.0154018001418606e-05
      bound: 9.0462054004255822e-05
      significant: true
    viscous:
      value: 0
      standard_error: 0
      bound: 0.00038192439707488042
      significant: false
  - joint: 6
    coulomb_positive:
      value: 0.23121500193041389
      standard_error: 3.2055225731202641e-05
      bound: 9.6165677193607924e-05
      significant: true
    coulomb_negative:
      value: -0.031443041828072019
      standard_error: 3.1790501387370145e-05
      bound: 9.5371504162110435e-05
      significant: true
    viscous:
      value: 0
      standard_error: 0
      bound: 0.00053178106075990172
      significant: false
  - joint: 7
    coulomb_positive:
      value: 0.2865914463761397
      standard_error: 3.0416713151065363e-05
      bound: 9.1250139453196084e-05
      significant: true
    coulomb_negative:
      value: -0.086559319647596972
      standard_error: 2.9592172246331301e-05
      bound: 8.8776516738993898e-05
      significant: true
    viscous:
      value: 0
      standard_error: 0
      bound: 0.00043216355461562323
      significant: false
