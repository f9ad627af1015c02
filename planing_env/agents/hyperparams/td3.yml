# rl-zoo3 format. TD3 with Gaussian action noise.
PlaningHull-v1: &irregular
  n_envs: 4
  n_timesteps: !!float 1.5e5
  policy: 'MlpPolicy'
  normalize: "{'norm_obs': True, 'norm_reward': True, 'clip_reward': 10.0}"
  learning_rate: !!float 1e-3
  buffer_size: 200000
  batch_size: 256
  learning_starts: 2000
  gamma: 0.99
  noise_type: 'normal'
  noise_std: 0.1
  policy_kwargs: "dict(net_arch=[64, 64])"

PlaningHullRegular-v1: &regular
  n_envs: 4
  n_timesteps: !!float 1.5e5
  policy: 'MlpPolicy'
  normalize: "{'norm_obs': True, 'norm_reward': True, 'clip_reward': 10.0}"
  learning_rate: !!float 1e-3
  buffer_size: 200000
  batch_size: 256
  learning_starts: 2000
  gamma: 0.99
  noise_type: 'normal'
  noise_std: 0.1
  policy_kwargs: "dict(net_arch=[64, 64])"

# -v2 (RK3, added resistance in waves): the -v1 settings (the agents' budgets were not retuned for it).
PlaningHull-v2: *irregular
PlaningHullRegular-v2: *regular
