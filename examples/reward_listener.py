#!/usr/bin/env python3
"""Example controller side of treward: listen to /reward and to the served reward model.

    roslaunch treward reward_listener.launch                    # reward_server + this node
    rosrun treward reward_listener.py _log_period:=5.0          # next to a running reward_server

What it does, as a template for a controller that consumes the learned reward:
  * subscribes to `reward` (treward/RewardStamped: reward and per-term term_values) and logs, at
    most once per ~log_period seconds, the mean reward and the mean contribution of each term
    (by the term's readable monomial) over the messages since the last log (a line covers one
    model revision: rewards of a new revision start a new window);
  * subscribes to `reward_server/reward_model` (treward/RewardModel, latched; the server adds 1
    to its revision on every amendment or accepted new model) and logs the model when it first
    arrives and, when the revision changes, which weights changed;
  * publishes what it logs, so other nodes (and the rostest) can see it:
      ~summary    std_msgs/String  each periodic contribution line
      ~amendment  std_msgs/String  (latched) the last revision change, e.g.
                  "revision 1 -> 2: x: 2 -> 4"
    and sets the parameter ~last_revision to the revision of the model it last received.

Parameters: ~reward_topic (default "reward"), ~model_topic (default
"reward_server/reward_model"), ~log_period (s, default 2.0), ~max_terms (terms shown per line,
largest mean |contribution| first, default 8).
"""
import threading

import rospy
from std_msgs.msg import String
from treward.msg import RewardModel, RewardStamped


def term_name(model, term):
    """Readable monomial of a term: its expr, else built from index/power and state names."""
    if term.expr:
        return term.expr
    parts = []
    for i, p in zip(term.index, term.power):
        name = model.state_names[i] if i < len(model.state_names) else 's%d' % i
        parts.append(name if p == 1 else '%s^%d' % (name, p))
    return '*'.join(parts)


def term_key(term):
    return (tuple(term.index), tuple(term.power))


def describe_change(old, new):
    """What changed between two RewardModel messages: weights by term, added/removed terms."""
    before = {term_key(t): (term_name(old, t), t.weight) for t in old.terms}
    after = {term_key(t): (term_name(new, t), t.weight) for t in new.terms}
    changes = []
    for t in new.terms:
        k = term_key(t)
        name, w = after[k]
        if k not in before:
            changes.append('%s: new term, weight %.6g' % (name, w))
        elif before[k][1] != w:
            changes.append('%s: %.6g -> %.6g' % (name, before[k][1], w))
    for t in old.terms:
        if term_key(t) not in after:
            changes.append('%s: removed' % term_name(old, t))
    if list(old.state_offset) != list(new.state_offset) or list(old.state_scale) != list(new.state_scale):
        changes.append('normalizer changed')
    return '; '.join(changes) if changes else 'no weight changed'


class RewardListener(object):
    def __init__(self):
        self.log_period = float(rospy.get_param('~log_period', 2.0))
        self.max_terms = int(rospy.get_param('~max_terms', 8))
        self.lock = threading.Lock()
        self.model = None
        self.sums = []
        self.reward_sum = 0.0
        self.count = 0
        self.last_revision_seen = None  # model_revision of the last /reward message
        self.summary_pub = rospy.Publisher('~summary', String, queue_size=10)
        self.amendment_pub = rospy.Publisher('~amendment', String, queue_size=1, latch=True)
        self.model_sub = rospy.Subscriber(rospy.get_param('~model_topic', 'reward_server/reward_model'),
                                          RewardModel, self.on_model, queue_size=10)
        self.reward_sub = rospy.Subscriber(rospy.get_param('~reward_topic', 'reward'), RewardStamped,
                                           self.on_reward, queue_size=1000, tcp_nodelay=True)
        self.timer = rospy.Timer(rospy.Duration(self.log_period), self.on_timer)

    def on_model(self, msg):
        with self.lock:
            old = self.model
            self.model = msg
            if old is not None and len(old.terms) != len(msg.terms):
                self.sums, self.reward_sum, self.count = [], 0.0, 0
        rospy.set_param('~last_revision', int(msg.revision))
        if old is None:
            rospy.loginfo('reward_listener: model revision %d (%s, %d terms): R = %s', msg.revision,
                          msg.task or 'no task', len(msg.terms), msg.expression)
        elif old.revision != msg.revision:
            text = 'revision %d -> %d: %s' % (old.revision, msg.revision, describe_change(old, msg))
            rospy.loginfo('reward_listener: amendment: %s', text)
            rospy.loginfo('reward_listener: now R = %s', msg.expression)
            self.amendment_pub.publish(String(data=text))

    def on_reward(self, msg):
        with self.lock:
            # one revision per contribution line: a new revision starts a new window
            if len(self.sums) != len(msg.term_values) or msg.model_revision != self.last_revision_seen:
                self.sums = [0.0] * len(msg.term_values)
                self.reward_sum, self.count = 0.0, 0
            for k, v in enumerate(msg.term_values):
                self.sums[k] += v
            self.reward_sum += msg.reward
            self.count += 1
            self.last_revision_seen = msg.model_revision

    def on_timer(self, _event):
        with self.lock:
            if self.count == 0:
                return
            n = self.count
            means = [s / n for s in self.sums]
            mean_r = self.reward_sum / n
            revision = self.last_revision_seen
            model = self.model
            self.sums = [0.0] * len(self.sums)
            self.reward_sum, self.count = 0.0, 0
        if model is not None and len(model.terms) == len(means):
            names = [term_name(model, t) for t in model.terms]
        else:
            names = ['term%d' % k for k in range(len(means))]
        order = sorted(range(len(means)), key=lambda k: -abs(means[k]))
        shown = ', '.join('%s %+.4g' % (names[k], means[k]) for k in order[:self.max_terms])
        if len(order) > self.max_terms:
            shown += ', ... (%d more)' % (len(order) - self.max_terms)
        line = 'revision %s: %d rewards, mean R %.4g = %s' % (revision, n, mean_r, shown)
        rospy.loginfo('reward_listener: %s', line)
        self.summary_pub.publish(String(data=line))


def main():
    rospy.init_node('reward_listener')
    RewardListener()
    rospy.spin()


if __name__ == '__main__':
    main()
