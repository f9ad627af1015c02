# rl-zoo3 format. PPO on the native batched env (planing_env.envs.sb3.PlaningHullSB3VecEnv).
# Budget: the README's main job trains this on a 2-core machine in about 5 minutes (≤ 15 with evaluation).
PlaningHull-v1: &irregular
  n_envs: 16
  n_timesteps: !!float 2e6
  policy: 'MlpPolicy'
  normalize: "{'norm_obs': True, 'norm_reward': True, 'clip_reward': 10.0}"
  n_steps: 256
  batch_size: 512
  n_epochs: 5
  gamma: 0.99
  gae_lambda: 0.95
  learning_rate: !!float 3e-4
  clip_range: 0.2
  ent_coef: 0.0
  use_sde: False
  policy_kwargs: "dict(log_std_init=-1.0, net_arch=dict(pi=[64, 64], vf=[64, 64]))"

PlaningHullRegular-v1: &regular
  n_envs: 16
  n_timesteps: !!float 6e5
  policy: 'MlpPolicy'
  normalize: "{'norm_obs': True, 'norm_reward': True, 'clip_reward': 10.0}"
  n_steps: 256
  batch_size: 512
  n_epochs: 5
  gamma: 0.99
  gae_lambda: 0.95
  learning_rate: !!float 3e-4
  policy_kwargs: "dict(log_std_init=-1.0, net_arch=dict(pi=[64, 64], vf=[64, 64]))"

# -v2 (RK3, added resistance in waves): the -v1 settings (the agents' budgets were not retuned for it).
PlaningHull-v2: *irregular
PlaningHullRegular-v2: *regular
