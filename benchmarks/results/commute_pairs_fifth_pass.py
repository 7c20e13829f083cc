import sys; sys.path.insert(0, 'tests')
from test_check_fifth_pass import _explored
for key, n in (("i2-k1", 3000), ("i4-k1", 3000), ("i3-k1", 2000)):
    system, m, states = _explored(key, n)
    tot = same = 0
    for s in states:
        acts = m.actions(s)
        for a in acts:
            if a.kind != "move":
                continue
            t = m.next_state(s, a)
            for b in acts:
                if b.kind != "look" or b.robot == a.robot:
                    continue
                tot += 1
                sb = m.next_state(s, b)
                tb_list = [e for e in m.actions(t) if e == b]
                if not tb_list:
                    continue
                tb = m.next_state(t, tb_list[0])
                iss_s = m.step_issues(s, b); iss_t = m.step_issues(t, tb_list[0])
                rs, rt = sb.robots[b.robot], tb.robots[b.robot]
                g_s = getattr(sb, "ghost", ())[b.robot] if getattr(sb, "ghost", ()) else None
                g_t = getattr(tb, "ghost", ())[b.robot] if getattr(tb, "ghost", ()) else None
                gs = None if g_s is None else (g_s[0], g_s[1])
                gt = None if g_t is None else (g_t[0], g_t[1])
                if rs.dest == rt.dest and rs.reason == rt.reason and [i["kind"] for i in iss_s] == [i["kind"] for i in iss_t] and gs == gt:
                    same += 1
    print(key, len(states), "Move_i/Look_j pairs", tot, "commute fully (record, issues, ghost V_j)", same)
