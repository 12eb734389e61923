// Checks the type jar the way lcm-spy uses it: lcm-spy's own type database (lcm.spy.LCMTypeDatabase)
// finds the types on $CLASSPATH by fingerprint, and every event of a naowalk log decodes with the
// class it finds. Usage: CLASSPATH=naowalk_lcmtypes.jar java -cp lcm.jar SpyTypesCheck.java LOG
import java.io.ByteArrayOutputStream;
import java.io.EOFException;
import java.io.PrintStream;
import java.util.Map;
import java.util.TreeMap;

public class SpyTypesCheck {
  private static final Map<String, String> CHANNEL_TYPES = Map.of(
      "NAOWALK_PARAMS", "naowalk.walk_params_t",
      "NAOWALK_STATE", "naowalk.walk_state_t",
      "NAOWALK_STABILITY", "naowalk.stability_t",
      "NAOWALK_TIMING", "naowalk.controller_timing_t",
      "NAOWALK_TRUTH", "naowalk.sim_truth_t");

  private static String discoveryLog = "";

  private static void fail(String message) {
    System.err.print(discoveryLog);
    System.err.println("SpyTypesCheck: " + message);
    System.exit(1);
  }

  public static void main(String[] args) throws Exception {
    // The discovery also tries every class of lcm.jar and reports those needing jchart2d (not on
    // this classpath): keep its output for a failure message only.
    PrintStream out = System.out, err = System.err;
    ByteArrayOutputStream discovery = new ByteArrayOutputStream();
    System.setOut(new PrintStream(discovery, true));
    System.setErr(new PrintStream(discovery, true));
    lcm.spy.LCMTypeDatabase types = new lcm.spy.LCMTypeDatabase();
    System.setOut(out);
    System.setErr(err);
    discoveryLog = discovery.toString();
    lcm.logging.Log log = new lcm.logging.Log(args[0], "r");
    Map<String, Integer> counts = new TreeMap<>();
    while (true) {
      lcm.logging.Log.Event event;
      try {
        event = log.readNext();
      } catch (EOFException end) {
        break;
      }
      long fingerprint = 0;
      for (int i = 0; i < 8; ++i) fingerprint = (fingerprint << 8) | (event.data[i] & 0xff);
      Class<?> type = types.getClassByFingerprint(fingerprint);
      if (type == null) fail("no class on CLASSPATH for the message on " + event.channel);
      if (!type.getName().equals(CHANNEL_TYPES.get(event.channel))) {
        fail(event.channel + " decoded as " + type.getName());
      }
      Object message = type.getConstructor(byte[].class).newInstance((Object) event.data);
      long utime = type.getField("utime").getLong(message);
      if (utime != event.utime) fail(event.channel + ": utime " + utime + " != " + event.utime);
      counts.merge(event.channel, 1, Integer::sum);
    }
    if (!counts.keySet().equals(CHANNEL_TYPES.keySet())) fail("channels " + counts.keySet());
    System.out.println("SpyTypesCheck: every event decoded " + counts);
  }
}
