// Runs the real lcm-spy (lcm.spy.Spy, with its window on the test's Xvfb
// display) for a while, then prints what it made of every channel it saw: the
// class it decoded the channel with, or UNDECODABLE when no type on the class
// path matched the fingerprint. It lives in package lcm.spy to read Spy's
// package-private channel table; scripts/lcm-spy starts it in place of Spy
// (HFR_LCM_SPY_MAIN), so the launcher's class path and URL are what is tested.
package lcm.spy;

import java.util.ArrayList;

public class SpyProbe
{
    public static void main(String[] args) throws Exception
    {
        String url = null;
        double seconds = 8.0;
        for (String a : args) {
            if (a.startsWith("--lcm-url=")) url = a.substring("--lcm-url=".length());
            else if (a.startsWith("--probe-seconds=")) seconds = Double.parseDouble(a.substring("--probe-seconds=".length()));
        }
        Spy spy = new Spy(url);
        System.out.println("SPY started");
        System.out.flush();
        Thread.sleep((long) (seconds * 1000.0));

        ArrayList<ChannelData> channels;
        synchronized (spy) {
            channels = new ArrayList<ChannelData>(spy.channelList);
        }
        for (ChannelData cd : channels) {
            System.out.println("SPY CHANNEL " + cd.name + " " + (cd.cls == null ? "UNDECODABLE" : cd.cls.getName())
                               + " received=" + cd.nreceived + " errors=" + cd.nerrors);
        }
        System.out.println("SPY done");
        System.out.flush();
        System.exit(0);
    }
}
