"""A random agent looping over povbench.Env, Gymnasium style, and the map
of its last episode.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/random_agent.py \\
        scenarios/env1.json --episodes 3 --render /tmp/random-agent.png
"""

import argparse

import numpy as np

import povbench


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario")
    parser.add_argument("--episodes", type=int, default=3)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--render", help="PNG of the last episode's map")
    args = parser.parse_args()

    env = povbench.Env(args.scenario, sensors=("mask",))
    print("observation space:", env.observation_space)
    print("action space:", env.action_space)
    env.action_space.seed(args.seed)
    for k in range(args.episodes):
        obs, info = env.reset(seed=args.seed + k)
        total, steps, done = 0.0, 0, False
        while not done:
            # Forward only, so that the walk goes somewhere.
            action = env.action_space.sample()
            action[0] = abs(action[0])
            obs, reward, terminated, truncated, info = env.step(action)
            total += reward
            steps += 1
            done = terminated or truncated
        print(f"episode {k}: pair {info['pair']}, {info['outcome']} after "
              f"{steps} steps, return {total:.2f}, "
              f"{np.mean(obs['mask'] == 255):.0%} of the last view navigable")
    if args.render:
        from PIL import Image
        Image.fromarray(env.render()).save(args.render)
        print(f"wrote {args.render}")


if __name__ == "__main__":
    main()
