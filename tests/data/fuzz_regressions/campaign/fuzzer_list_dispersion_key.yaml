# scena
name: mc3ееееееееееееееееееееееееее
base: closed_loop_base.yaml
seed: 2027
monte_carlo:
  runs: 3
  dispersions:
    €€€€€€€€€€€€€€€€€€€€€€„€€€€€€€€€€€€€€€€€€€€€€€€€€€ope.infper€€€€€€€€€€€€€€€€€€€€€€€ating_poi€€€€€nt.t1_R: {normal: [520, 5]}
    disturbaes.h€or.kci_deg_pДДДДДДДДДДДДДДДДЯЯЯЯЯЯЯЯЯЯЯЪЯЯЯЯЯЯДФДДДДДДДДДДДДДДДДДДДДДДДДДДДДДДДДДДДДДнннннн    disturbaes.hor.ki_deg_pДнннннннннннer_i?n_Ss: {&hoice: [2.љ0 1.5, 2.05, 2.0]}
