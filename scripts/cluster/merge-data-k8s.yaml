# merge-data after the Indexed Job of gen-data-k8s.yaml completed: checks every shard, writes
# /data/train/index.json, fails (exit 2) on a missing, corrupt or foreign shard.
apiVersion: batch/v1
kind: Job
metadata:
  name: shelfplan-merge-data
  annotations:
    shelfplan/run-after: shelfplan-gen-data
spec:
  backoffLimit: 0
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: merge-data
          image: shelfplan:latest
          command: ["/opt/shelfplan/build/bin/shelfplan", "merge-data", "/data/train"]
          volumeMounts:
            - {name: data, mountPath: /data}
      volumes:
        - name: data
          persistentVolumeClaim: {claimName: shelfplan-data}
